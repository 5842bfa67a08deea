vs_1_1
dcl_position v0
mov v1, v0
mov oPos, v0
