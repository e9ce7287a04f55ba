Step: 1
p(1)
p(2)
p(3)
p(4)
Step: 2
p(1)
p(2)
p(3)
p(4)
Step: 3
p(1)
p(2)
p(3)
p(4)
Step: 4
p(1)
p(1) p(2) p(3) p(4) show
p(1) p(2) p(3) p(4) show
p(1) p(2) p(3) p(4) show
p(1) p(2) p(3) p(4) show
p(2)
p(3)
p(4)
SAT
