name: x
[a]: 1
