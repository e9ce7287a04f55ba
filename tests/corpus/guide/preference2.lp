#preference(p2,subset){ a(X) : dom(X); b(X) : dom(X) }.
#optimize(p2).
