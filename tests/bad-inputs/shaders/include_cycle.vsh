vs_1_1
#include "include_cycle_a.inc"
dcl_position v0
mov oPos, v0
