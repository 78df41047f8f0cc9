/* A stand-in for Windows' bcryptprimitives.dll, for the wine tests only: Rust's standard
 * library (1.78 and later) draws random numbers (the seeds of its hash maps) from
 * ProcessPrng, which bcryptprimitives.dll exports on Windows 10 and 11 but Wine 8.0's does
 * not. Placed beside the test host, it answers ProcessPrng from advapi32's RtlGenRandom
 * (SystemFunction036), which Wine has. Never shipped in an FMU. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
