#preference(p3,less(cardinality)){ b(X) : dom(X) }.
#optimize(p3).
