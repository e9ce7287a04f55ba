#preference(p1,subset){ a(X) : dom(X) }.
#optimize(p1).
