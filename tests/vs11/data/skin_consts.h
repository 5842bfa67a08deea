// Constant register layout of the skinning test shader (DX8 SDK style).
#define CV_CONSTANTS     0   // c0 = (0, 1, 0.5, 765.01)
#define CV_LIGHT_DIR     1
#define CV_WORLDVIEWPROJ 2   // c2..c5
#define CV_BONESTART     9   // 3 registers per bone
