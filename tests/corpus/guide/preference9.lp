#preference(p1,subset){            a(X) : dom(X) }.
#preference(p3,less(cardinality)){ b(X) : dom(X) }.
#preference(p10,pareto){            **p1;   **p3 }.
#optimize(p10).
