b(t).
