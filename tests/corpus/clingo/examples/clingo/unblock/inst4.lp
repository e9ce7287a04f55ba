target(8,5,4).

field(1..6,1..6).

target(8,5,4).

stone(7,x,1,6,3).
stone(8,x,1,4,2).
stone(5,x,5,3,2).
stone(1,x,1,1,3).
stone(6,y,6,4,3).
stone(4,y,3,3,3).
stone(3,y,1,2,2).
stone(2,y,5,1,2).
