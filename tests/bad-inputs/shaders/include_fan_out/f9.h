mov r0, v0
