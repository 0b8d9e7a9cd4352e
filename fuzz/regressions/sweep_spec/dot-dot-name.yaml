name: ..
base: linear
cases: 2
