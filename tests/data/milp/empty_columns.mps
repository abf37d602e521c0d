* Issue 14: rows without columns; optimal, objective 0
NAME empty_columns
ROWS
 N obj
 L c1
 G c2
COLUMNS
RHS
 RHS c1 1
 RHS c2 -1
ENDATA
