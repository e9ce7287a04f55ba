field(1..6,1..6).

stone(1, x,1,3,2).
stone(2, x,1,4,2).
stone(3, x,1,5,2).
stone(4, x,1,6,2).
stone(5, x,4,1,2).
stone(6, x,3,2,2).
stone(7, x,5,4,2).
stone(8, x,4,5,3).
stone(9, x,4,6,3).
stone(10,y,3,3,2).
stone(11,y,3,5,2).
stone(12,y,4,3,2).
stone(13,y,5,2,2).
stone(14,y,6,1,3).

target(1,5,3).
