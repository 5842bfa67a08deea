const DWORD g_vs[] = {
    0xfffe0101, 0x00000001, 0xc00f0000, D3DSIO_END,
    0x90e40000, 0x0000ffff,
};
