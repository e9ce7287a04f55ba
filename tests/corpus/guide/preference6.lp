#preference(p6,poset){ a(X) >> b(X) : dom(X) }.
#optimize(p6).
