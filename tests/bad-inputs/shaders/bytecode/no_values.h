const DWORD g_vs[] = { };
