// GS_HD marks functions that run on the host and, under nvcc, on the device. Physics headers use it
// and nothing else from CUDA, so the same source builds for the CPU backend and the CUDA backend.
#pragma once

//
// GS_HD_TEMPLATE goes before a GS_HD template that calls its executor's members: a host executor's
// are host functions, a device executor's (core/cuda/persistent_executor.h) device ones, and each
// instantiation runs only where its executor's do, so nvcc's check of the calls is off there.
#if defined(__CUDACC__)
#define GS_HD __host__ __device__
#define GS_INLINE __forceinline__
#define GS_HD_TEMPLATE _Pragma("nv_exec_check_disable")
#else
#define GS_HD
#define GS_INLINE inline
#define GS_HD_TEMPLATE
#endif
