name: a
name: b
cases: 2
