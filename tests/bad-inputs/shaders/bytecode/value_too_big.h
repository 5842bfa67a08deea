// A DWORD array with a value that does not fit 32 bits.
const DWORD g_vs[] = {
    0xfffe0101, 0x00000001, 0xc00f0000,
    0x190e40000, 0x0000ffff,
};
