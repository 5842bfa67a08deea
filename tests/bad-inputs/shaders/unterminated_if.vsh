vs_1_1
#if 1
dcl_position v0
mov oPos, v0
