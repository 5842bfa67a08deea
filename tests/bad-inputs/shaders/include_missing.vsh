vs_1_1
#include "no_such_file.inc"
dcl_position v0
mov oPos, v0
