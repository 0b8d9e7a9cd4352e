cases: 2
base: ../../etc/passwd
