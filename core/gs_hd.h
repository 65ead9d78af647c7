// GS_HD marks functions that run on the host and, under nvcc, on the device. Physics headers use it
// and nothing else from CUDA, so the same source builds for the CPU backend and the CUDA backend.
#pragma once

#if defined(__CUDACC__)
#define GS_HD __host__ __device__
#define GS_INLINE __forceinline__
#else
#define GS_HD
#define GS_INLINE inline
#endif
