vs_1_1
dcl_position v0
mov_sat oPos, v0
