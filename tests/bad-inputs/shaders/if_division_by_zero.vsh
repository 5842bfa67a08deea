vs_1_1
#if 1 / 0
#endif
dcl_position v0
mov oPos, v0
