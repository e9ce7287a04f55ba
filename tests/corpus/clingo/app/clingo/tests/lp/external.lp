p(true;false;free;release;undefined).

#external a(X) : p(X). [X]
