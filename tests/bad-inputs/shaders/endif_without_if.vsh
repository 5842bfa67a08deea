vs_1_1
#endif
dcl_position v0
mov oPos, v0
