name: x
]
