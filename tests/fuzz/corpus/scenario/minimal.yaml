duration: 0.4
