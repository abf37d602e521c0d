\ Issue 14: a feasible LP whose objective coefficient is out of range (reported as infeasible once)
Minimize
 obj: -1e308 x + y
Subject To
 c: x + y >= 1
 d: x <= 2
End
