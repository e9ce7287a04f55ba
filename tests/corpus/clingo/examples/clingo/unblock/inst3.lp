field(1..6,1..6).
stone(1,x,2,3,2).
stone(2,x,2,4,2).
stone(3,x,4,5,2).
stone(4,y,1,2,2).
stone(5,y,2,5,2).
stone(6,y,3,5,2).
stone(7,y,4,2,3).
stone(8,y,6,2,3).

target(1,5,3).
