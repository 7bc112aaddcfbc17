a: &x [1, 2]
duration: *x
actors: *x
