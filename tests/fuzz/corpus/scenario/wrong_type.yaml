duration: [1, 2]
seed: abc
