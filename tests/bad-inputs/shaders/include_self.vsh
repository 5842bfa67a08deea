vs_1_1
#include "include_self.vsh"
dcl_position v0
mov oPos, v0
