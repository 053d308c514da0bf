// The anchor of a built-in block library (see blocksim_block_anchor
// in cmake/BlocksimLibraries.cmake): programs reference it so the library, whose
// blocks register themselves when it is loaded, is never dropped as unused.
extern "C" __attribute__((visibility("default"))) void BLOCKSIM_LIBRARY_ANCHOR() {}
