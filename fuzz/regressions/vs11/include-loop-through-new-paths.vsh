vs.1.1
#include "sub/main.vsh"
#include "sub/main.vsh"
mov oPos, v0
