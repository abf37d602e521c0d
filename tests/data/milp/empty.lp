\ Issue 14: a model without rows or columns is optimal with objective 0
Minimize
 obj:
Subject To
End
