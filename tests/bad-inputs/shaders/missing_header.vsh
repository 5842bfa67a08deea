; no version header: the first statement is a declaration
dcl_position v0
m4x4 oPos, v0, c0
