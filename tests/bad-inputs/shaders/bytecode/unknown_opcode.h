// The second instruction is not a vs_1_1 opcode.
const DWORD g_vs[] = {
    0xfffe0101,
    0x00000001, 0xc00f0000, 0x90e40000,
    0x00000042, 0xc00f0000, 0x90e40000,
    0x0000ffff,
};
