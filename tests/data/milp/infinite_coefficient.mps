* Issue 14: an infinite matrix coefficient (once solved as optimal 0 at a point violating c1)
NAME infinite_coefficient
ROWS
 N obj
 G c1
COLUMNS
 x obj 1 c1 inf
 y obj 1 c1 1
RHS
 RHS c1 1
ENDATA
