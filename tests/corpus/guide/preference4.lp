#preference(p4,minmax){ 
  a,1,X :: a(X) : dom(X);
  b,1,X :: b(X) : dom(X)
}.
#optimize(p4).
