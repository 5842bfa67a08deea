vs_1_1
dcl_position v0
add oPos, c0, c1
