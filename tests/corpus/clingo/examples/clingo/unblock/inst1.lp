field(1..6,1..6).

stone(1, y,1,1,2).
stone(2, x,2,1,3).
stone(3, y,5,1,2).
stone(4, y,6,1,3).
stone(5, y,3,2,2).
stone(6, x,4,3,2).
stone(7, x,1,4,3).
stone(8, y,4,4,2).
stone(9, x,5,5,2).
stone(10,x,1,6,2).
stone(11,x,3,6,2).

target(6,5,3).
