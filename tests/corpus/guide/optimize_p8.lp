#optimize(p8).

