/* A stand-in for Windows' bcryptprimitives.dll, for the Wine test prefix only (Debian 12's
 * Wine 8 has none, and Rust's standard library imports ProcessPrng from it). Every Windows
 * 10 or newer has the real one: this file is never built into or shipped with an FMU.
 * ProcessPrng fills a buffer with random bytes; here over advapi32's RtlGenRandom, which
 * advapi32 exports as SystemFunction036. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length)
{
    while (length > 0) {
        ULONG chunk = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk))
            return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
