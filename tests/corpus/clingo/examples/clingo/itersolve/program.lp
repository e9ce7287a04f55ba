{a;b;c}.
