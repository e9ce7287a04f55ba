#preference(p5,aso){ a(X) >> b(X) : dom(X) }.
#optimize(p5).
