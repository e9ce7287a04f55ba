#preference(p1,subset){            a(X) : dom(X) }.
#preference(p3,less(cardinality)){ b(X) : dom(X) }.
#preference(p8,neg){               **p1          }.
#preference(p9,and){               **p1;    **p3 }.
#preference(p10,pareto){           **p1;    **p3 }.
#preference(p11,lexico){        1::**p1; 2::**p3 }.
