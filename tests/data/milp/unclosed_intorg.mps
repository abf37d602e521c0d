* max x + y with x + y <= 3.5, x, y integer in [0, 3]: the INTORG block is never closed, so
* both columns are integer and the optimum is 3 (3.5 if they were continuous).
NAME unclosed_intorg
OBJSENSE
    MAX
ROWS
 N obj
 L c1
COLUMNS
 M0 'MARKER' 'INTORG'
 x obj 1 c1 1
 y obj 1 c1 1
RHS
 rhs c1 3.5
BOUNDS
 UP bnd x 3
 UP bnd y 3
ENDATA
