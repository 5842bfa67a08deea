vs.1.1
; sub is a symbolic link to this folder: every #include names a new path to this file
#include "sub/main.vsh"
mov oPos, v0
