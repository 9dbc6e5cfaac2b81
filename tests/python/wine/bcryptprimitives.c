/* A test-only stand-in for Windows 10's bcryptprimitives.dll, which Wine 8 lacks: Rust's std
 * (so every win64 FMU binary and the test master) imports its ProcessPrng to seed HashMaps.
 * It fills the buffer from RtlGenRandom (advapi32's SystemFunction036), which Wine has.
 * Built by tests/python/test_windows.py with the pinned zig; never shipped in an FMU. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG n = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!SystemFunction036(data, n)) {
            return FALSE;
        }
        data += n;
        length -= n;
    }
    return TRUE;
}
