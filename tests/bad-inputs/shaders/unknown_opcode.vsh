vs_1_1
dcl_position v0
frob oPos, v0, c0
