// GPU volumes for the ray-marcher, all on the simulation's stream with one wait per frame:
//   1. bounds: min/max of the positions (warp reductions, then atomics on order-preserving integer
//      keys); one thread fits the grid to them with fit_volume_grid_to_box, the host's function;
//   2. bins of edge >= h (at most kBinsPerAxis per axis) over the grid, particles sorted by
//      (bin, id) with the backend's CellSort and copied in that order as float4 (x, y, z, T);
//   3. one thread per texel of the fixed resolution^3 texture sums the particles of the bins its
//      voxel's support reaches, with the GS_HD weights of splat_volume.h (2.34, 2.37) and
//      texel_from_sums (zero beyond the grid); voxels that reach the active threshold reduce their
//      index box for the shader's march box;
//   4. the texels are copied into the mapped GL texture (device to device), grid and box to the
//   host.
// Gathering needs no atomics on the volume, and the (bin, id) order makes every voxel's sum the
// same from run to run. The texture never changes size, so it is registered with CUDA once.
#include "render/cuda/cuda_volume.h"

// cuda_gl_interop.h wants the GL types first; only its enums and types are used.
#include <GL/gl.h>
#include <cuda_gl_interop.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <string>
#include <vector>

#include "core/cuda/cell_sort.h"
#include "core/cuda/cuda_check.h"
#include "core/cuda/cuda_executor.h"
#include "core/cuda/cuda_handles.h"
#include "core/cuda/device_buffer.h"
#include "core/error.h"

namespace gs::render {
namespace {

constexpr int kBlock = 256;

// Floats ordered as their integer keys (sign-magnitude to two's complement), so integer atomics
// find float minima and maxima.
__device__ int order_key(float f) {
  const int i = __float_as_int(f);
  return i >= 0 ? i : i ^ 0x7fffffff;
}

constexpr int kBinsPerAxis = 32;
constexpr int kBins = kBinsPerAxis * kBinsPerAxis * kBinsPerAxis;

struct BinGrid {
  float origin[3];  // [m] the volume grid's corner
  float edge;       // [m] bin edge, >= h
  int nx, ny, nz;   // [bins]
};

// What one frame's kernels share, written on the device by fit_layout; the host reads it back.
struct Layout {
  VolumeGrid grid;
  BinGrid bins;
  int first_bad;  // [-] first slot with a non-finite coordinate, or n
  int active[6];  // [voxels] min i, j, k, max i, j, k of the voxels that reach the threshold
};

// reduce[0..2] min keys, [3..5] max keys, [6] first slot with a non-finite coordinate (or n).
__global__ void init_reduce(int* reduce, int n) {
  const int a = threadIdx.x;
  if (a < 3) {
    reduce[a] = INT_MAX;
    reduce[3 + a] = INT_MIN;
  }
  if (a == 0) reduce[6] = n;
}

template <typename Real>
__global__ void reduce_bounds(int n, const Real* x, const Real* y, const Real* z, int* reduce) {
  int lo[3] = {INT_MAX, INT_MAX, INT_MAX}, hi[3] = {INT_MIN, INT_MIN, INT_MIN}, bad = n;
  for (int i = blockIdx.x * blockDim.x + threadIdx.x; i < n; i += gridDim.x * blockDim.x) {
    const float p[3] = {float(x[i]), float(y[i]), float(z[i])};
    for (int a = 0; a < 3; ++a) {
      if (!isfinite(p[a])) {
        bad = min(bad, i);
        continue;
      }
      lo[a] = min(lo[a], order_key(p[a]));
      hi[a] = max(hi[a], order_key(p[a]));
    }
  }
  for (int a = 0; a < 3; ++a) {
    lo[a] = __reduce_min_sync(0xffffffffu, lo[a]);
    hi[a] = __reduce_max_sync(0xffffffffu, hi[a]);
  }
  bad = __reduce_min_sync(0xffffffffu, bad);
  if ((threadIdx.x & 31) == 0) {
    for (int a = 0; a < 3; ++a) {
      atomicMin(&reduce[a], lo[a]);
      atomicMax(&reduce[3 + a], hi[a]);
    }
    atomicMin(&reduce[6], bad);
  }
}

__device__ float from_order_key_device(int key) {
  return __int_as_float(key >= 0 ? key : key ^ 0x7fffffff);
}

// One thread: the grid (as the host would fit it) and the bins; a non-finite state gets a harmless
// one-voxel grid, the host reports it.
__global__ void fit_layout(const int* reduce, double h, int resolution, Layout* layout) {
  Layout& l = *layout;
  l.first_bad = reduce[6];
  const bool bad = reduce[0] > reduce[3];  // no finite coordinate at all, or none on some axis
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = bad ? 0.0 : from_order_key_device(reduce[a]);
    hi[a] = bad ? 0.0 : from_order_key_device(reduce[3 + a]);
  }
  l.grid = fit_volume_grid_to_box(lo, hi, h, resolution);
  const int dims[3] = {l.grid.nx, l.grid.ny, l.grid.nz};
  float longest = 0;
  for (int a = 0; a < 3; ++a) longest = fmaxf(longest, dims[a] * l.grid.voxel);
  l.bins.edge = fmaxf(float(h), longest / kBinsPerAxis);
  int* bins[3] = {&l.bins.nx, &l.bins.ny, &l.bins.nz};
  for (int a = 0; a < 3; ++a) {
    l.bins.origin[a] = l.grid.origin[a];
    *bins[a] = min(kBinsPerAxis, max(1, int(ceilf(dims[a] * l.grid.voxel / l.bins.edge))));
    l.active[a] = INT_MAX;
    l.active[3 + a] = INT_MIN;
  }
}

__device__ int bin_of(const BinGrid& b, float x, float y, float z) {
  const int i = min(b.nx - 1, max(0, int((x - b.origin[0]) / b.edge)));
  const int j = min(b.ny - 1, max(0, int((y - b.origin[1]) / b.edge)));
  const int k = min(b.nz - 1, max(0, int((z - b.origin[2]) / b.edge)));
  return (k * b.ny + j) * b.nx + i;
}

template <typename Real>
__global__ void assign_bins(int n, const Real* x, const Real* y, const Real* z,
                            const Layout* layout, int* bin) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) bin[i] = bin_of(layout->bins, float(x[i]), float(y[i]), float(z[i]));
}

template <typename Real>
__global__ void gather_sorted(int n, const int* order, const Real* x, const Real* y, const Real* z,
                              const Real* temperature, float uniform_temperature, float4* sorted) {
  const int k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k >= n) return;
  const int i = order[k];
  sorted[k] = make_float4(float(x[i]), float(y[i]), float(z[i]),
                          temperature != nullptr ? float(temperature[i]) : uniform_temperature);
}

// Distance from c to the slab [lo, lo + edge] of one bin along one axis; 0 inside it.
__device__ float slab_gap(float c, float lo, float edge) {
  return fmaxf(0.0f, fmaxf(lo - c, c - (lo + edge)));
}

// Texel v of the resolution^3 texture (i fastest).
__global__ void splat_voxels(int resolution, Layout* layout, const int* bin_start,
                             const float4* sorted, float h, float density_scale, float threshold,
                             float2* texels) {
  const VolumeGrid g = layout->grid;
  const BinGrid b = layout->bins;
  const long long texel_count = static_cast<long long>(resolution) * resolution * resolution;
  const long long v = static_cast<long long>(blockIdx.x) * blockDim.x + threadIdx.x;
  const int idx[3] = {int(v % resolution), int((v / resolution) % resolution),
                      int(v / (static_cast<long long>(resolution) * resolution))};
  const bool inside = v < texel_count && idx[0] < g.nx && idx[1] < g.ny && idx[2] < g.nz;
  float texel[2] = {0, 0};
  if (inside) {
    float c[3];
    int lo[3], hi[3];
    const int nb[3] = {b.nx, b.ny, b.nz};
    for (int a = 0; a < 3; ++a) {
      c[a] = g.origin[a] + (idx[a] + 0.5f) * g.voxel;
      lo[a] = max(0, int(floorf((c[a] - h - b.origin[a]) / b.edge)));
      hi[a] = min(nb[a] - 1, int(floorf((c[a] + h - b.origin[a]) / b.edge)));
    }
    const float inv_h2 = 1.0f / (h * h);
    // Rows of bins beyond the support are skipped and the others trimmed along x, with margins
    // (slack, reach2) that the rounding of bin_of and of q cannot bridge: every particle left out
    // has q >= 1, so the sums are the same bit for bit.
    const float slack = 0.01f * b.edge;
    const float reach2 = 1.01f * h * h;
    float density = 0, temperature = 0, weight = 0;
    for (int k = lo[2]; k <= hi[2]; ++k) {
      const float gz = fmaxf(0.0f, slab_gap(c[2], b.origin[2] + k * b.edge, b.edge) - slack);
      for (int j = lo[1]; j <= hi[1]; ++j) {
        const float gy = fmaxf(0.0f, slab_gap(c[1], b.origin[1] + j * b.edge, b.edge) - slack);
        const float rest = reach2 - gy * gy - gz * gz;
        if (rest <= 0.0f) continue;
        const float rx = sqrtf(rest) + slack;
        const int first = max(lo[0], int(floorf((c[0] - rx - b.origin[0]) / b.edge)));
        const int last = min(hi[0], int(floorf((c[0] + rx - b.origin[0]) / b.edge)));
        if (first > last) continue;
        // Bins first..last of a row are consecutive, so their particles are one range.
        const int row = (k * b.ny + j) * b.nx;
        const int end = bin_start[row + last + 1];
        for (int s = bin_start[row + first]; s < end; ++s) {
          const float4 p = sorted[s];
          const float dx = c[0] - p.x, dy = c[1] - p.y, dz = c[2] - p.z;
          const float q = (dx * dx + dy * dy + dz * dz) * inv_h2;
          if (q >= 1.0f) continue;
          density += density_weight_2_34(q);
          const float w = temperature_weight_2_37(q);
          temperature += p.w * w;
          weight += w;
        }
      }
    }
    texel_from_sums(density, temperature, weight, density_scale, texel);
  }
  if (v < texel_count) texels[v] = make_float2(texel[0], texel[1]);
  const bool reached = inside && texel[0] >= threshold;
  for (int a = 0; a < 3; ++a) {
    const int lo = __reduce_min_sync(0xffffffffu, reached ? idx[a] : INT_MAX);
    const int hi = __reduce_max_sync(0xffffffffu, reached ? idx[a] : INT_MIN);
    if ((threadIdx.x & 31) == 0 && lo <= hi) {
      atomicMin(&layout->active[a], lo);
      atomicMax(&layout->active[3 + a], hi);
    }
  }
}

double ms_since(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since)
      .count();
}

int blocks_for(long long n) {
  return static_cast<int>((n + kBlock - 1) / kBlock);
}

class CudaVolume final : public DeviceVolume {
 public:
  CudaVolume(const Simulation& sim, double h, double spacing, double uniform_temperature)
      : sim_(sim),
        h_(h),
        spacing_(spacing),
        uniform_temperature_(static_cast<float>(uniform_temperature)) {
    const DeviceState s = sim.device_state();
    if (!s.on_device())
      throw RunError("render: the CUDA volume needs a simulation whose state is on the GPU");
    if (!(h > 0) || !(spacing > 0))
      throw RunError("render: the CUDA volume needs h and spacing > 0, got h = " +
                     std::to_string(h) + " m, spacing = " + std::to_string(spacing) + " m");
    n_ = s.count;
    stream_ = static_cast<cudaStream_t>(s.stream);
    int device = 0, multiprocessors = 0;
    GS_CUDA_CHECK(cudaGetDevice(&device));
    GS_CUDA_CHECK(cudaDeviceGetAttribute(&multiprocessors, cudaDevAttrMultiProcessorCount, device));
    exec_ = std::make_unique<cuda::CudaExecutor>(stream_, multiprocessors);
    const std::size_t n = static_cast<std::size_t>(n_);
    reduce_ = cuda::DeviceBuffer<int>(7);
    layout_ = cuda::DeviceBuffer<Layout>(1);
    bin_ = cuda::DeviceBuffer<int>(n);
    order_ = cuda::DeviceBuffer<int>(n);
    sorted_ = cuda::DeviceBuffer<float4>(n);
    bin_start_ = cuda::DeviceBuffer<int>(kBins + 1);
    sort_ = std::make_unique<cuda::CellSort>(n_, kBins);
    for (cudaEvent_t& e : marks_) GS_CUDA_CHECK(cudaEventCreate(&e));
  }

  ~CudaVolume() override {
    if (resource_ != nullptr) cudaGraphicsUnregisterResource(resource_);
    for (cudaEvent_t e : marks_) cudaEventDestroy(e);
  }

  void build(unsigned texture, long long texture_id, int resolution, float threshold,
             VolumeGrid& grid, VoxelBox& active) override {
    const DeviceState s = sim_.device_state();
    if (s.count != n_)
      throw RunError("render: the simulation's particle count changed under the CUDA volume");
    if (resolution != resolution_) {
      resolution_ = resolution;
      texels_ = cuda::DeviceBuffer<float2>(static_cast<std::size_t>(resolution) * resolution *
                                           resolution);
    }
    if (texture != 0 && texture_id != texture_id_) register_texture(texture, texture_id);
    auto t = std::chrono::steady_clock::now();
    if (s.double_precision)
      splat<double>(s, resolution, threshold);
    else
      splat<float>(s, resolution, threshold);
    host_ms_[kLaunch] = ms_since(t);
    host_ms_[kMap] = host_ms_[kUnmap] = 0;
    if (texture != 0) copy_into_texture();
    GS_CUDA_CHECK(cudaEventRecord(marks_[kPhases], stream_));
    t = std::chrono::steady_clock::now();
    GS_CUDA_CHECK(cudaStreamSynchronize(stream_));
    host_ms_[kWait] = ms_since(t);
    const Layout& l = *layout_host_.get();
    if (l.first_bad < n_) {
      std::int32_t id = 0;
      GS_CUDA_CHECK(cudaMemcpy(&id, s.id + l.first_bad, sizeof id, cudaMemcpyDeviceToHost));
      throw RunError("render: particle " + std::to_string(id) + " has a non-finite position");
    }
    grid = l.grid;
    VoxelBox reached;
    for (int a = 0; a < 3; ++a) {
      reached.lo[a] = l.active[a];
      reached.hi[a] = l.active[3 + a];
    }
    active = grow_active_box(reached, l.grid);
  }

  std::vector<std::pair<std::string, double>> last_phases() const override {
    static constexpr const char* kNames[kPhases] = {"bounds+bins", "sort", "gather+splat",
                                                    "into texture"};
    static constexpr const char* kHostNames[kHostPhases] = {"host: launch", "map", "copy+unmap",
                                                            "wait (stream synchronize)"};
    std::vector<std::pair<std::string, double>> phases;
    for (int p = 0; p < kPhases; ++p) {
      // Timing is for reports only: a phase that cannot be timed reads NaN, it never stops a run.
      float ms = 0;
      const bool timed = cudaEventElapsedTime(&ms, marks_[p], marks_[p + 1]) == cudaSuccess;
      if (!timed) cudaGetLastError();  // clear it, or the next launch check would report it
      phases.emplace_back(kNames[p], timed ? double(ms) : std::nan(""));
    }
    for (int p = 0; p < kHostPhases; ++p) phases.emplace_back(kHostNames[p], host_ms_[p]);
    return phases;
  }

  std::vector<float> download_texels() const override {
    const VolumeGrid& g = layout_host_.get()->grid;
    std::vector<float2> all(static_cast<std::size_t>(resolution_) * resolution_ * resolution_);
    GS_CUDA_CHECK(cudaMemcpyAsync(all.data(), texels_.data(), all.size() * sizeof(float2),
                                  cudaMemcpyDeviceToHost, stream_));
    GS_CUDA_CHECK(cudaStreamSynchronize(stream_));
    std::vector<float> texels;
    texels.reserve(2 * static_cast<std::size_t>(g.nx) * g.ny * g.nz);
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const float2 t = all[(static_cast<std::size_t>(k) * resolution_ + j) * resolution_ + i];
          texels.push_back(t.x);
          texels.push_back(t.y);
        }
    return texels;
  }

 private:
  void register_texture(unsigned texture, long long texture_id) {
    if (resource_ != nullptr) GS_CUDA_CHECK(cudaGraphicsUnregisterResource(resource_));
    resource_ = nullptr;
    GS_CUDA_CHECK(cudaGraphicsGLRegisterImage(&resource_, texture, GL_TEXTURE_3D,
                                              cudaGraphicsRegisterFlagsWriteDiscard));
    texture_id_ = texture_id;
  }

  template <typename Real>
  void splat(const DeviceState& s, int resolution, float threshold) {
    const Real* x = static_cast<const Real*>(s.x);
    const Real* y = static_cast<const Real*>(s.y);
    const Real* z = static_cast<const Real*>(s.z);
    const Real* temperature = static_cast<const Real*>(s.temperature);
    int* reduce = reduce_.data();
    Layout* layout = layout_.data();

    GS_CUDA_CHECK(cudaEventRecord(marks_[0], stream_));
    init_reduce<<<1, 32, 0, stream_>>>(reduce, n_);
    reduce_bounds<Real>
        <<<std::min(blocks_for(n_), 1024), kBlock, 0, stream_>>>(n_, x, y, z, reduce);
    fit_layout<<<1, 1, 0, stream_>>>(reduce, h_, resolution, layout);
    assign_bins<Real><<<blocks_for(n_), kBlock, 0, stream_>>>(n_, x, y, z, layout, bin_.data());
    GS_CUDA_CHECK_LAUNCH("render bounds and bins");
    GS_CUDA_CHECK(cudaEventRecord(marks_[1], stream_));
    sort_->run(*exec_, n_, kBins, bin_.data(), s.id, bin_start_.data(), order_.data());
    GS_CUDA_CHECK(cudaEventRecord(marks_[2], stream_));
    gather_sorted<Real><<<blocks_for(n_), kBlock, 0, stream_>>>(
        n_, order_.data(), x, y, z, temperature, uniform_temperature_, sorted_.data());
    const float scale = static_cast<float>(density_scale(h_, spacing_));
    const long long texel_count = static_cast<long long>(resolution) * resolution * resolution;
    splat_voxels<<<blocks_for(texel_count), kBlock, 0, stream_>>>(
        resolution, layout, bin_start_.data(), sorted_.data(), float(h_), scale, threshold,
        texels_.data());
    GS_CUDA_CHECK_LAUNCH("render splat");
    GS_CUDA_CHECK(cudaMemcpyAsync(layout_host_.get(), layout, sizeof(Layout),
                                  cudaMemcpyDeviceToHost, stream_));
    GS_CUDA_CHECK(cudaEventRecord(marks_[3], stream_));
  }

  void copy_into_texture() {
    auto t = std::chrono::steady_clock::now();
    GS_CUDA_CHECK(cudaGraphicsMapResources(1, &resource_, stream_));
    host_ms_[kMap] = ms_since(t);
    t = std::chrono::steady_clock::now();
    cudaArray_t array = nullptr;
    GS_CUDA_CHECK(cudaGraphicsSubResourceGetMappedArray(&array, resource_, 0, 0));
    cudaMemcpy3DParms copy{};
    copy.srcPtr =
        make_cudaPitchedPtr(texels_.data(), resolution_ * sizeof(float2), resolution_, resolution_);
    copy.dstArray = array;
    copy.extent = make_cudaExtent(resolution_, resolution_, resolution_);
    copy.kind = cudaMemcpyDeviceToDevice;
    GS_CUDA_CHECK(cudaMemcpy3DAsync(&copy, stream_));
    // Unmapping orders the copy before any GL work issued after it.
    GS_CUDA_CHECK(cudaGraphicsUnmapResources(1, &resource_, stream_));
    host_ms_[kUnmap] = ms_since(t);
  }

  const Simulation& sim_;
  double h_;                   // [m] splat radius
  double spacing_;             // [m] rest lattice spacing
  float uniform_temperature_;  // [degC] of every particle when the state has no temperatures
  int n_ = 0;
  cudaStream_t stream_ = nullptr;
  std::unique_ptr<cuda::CudaExecutor> exec_;  // direct launches on the simulation's stream
  cuda::DeviceBuffer<int> reduce_;            // [-] (7) bounds keys, first bad slot
  cuda::DeviceBuffer<Layout> layout_;         // (1) this frame's grid, bins, active box
  cuda::PinnedValue<Layout> layout_host_;     // its copy on the host
  cuda::DeviceBuffer<int> bin_;               // [-] (n) bin of each slot
  cuda::DeviceBuffer<int> order_;             // [-] (n) sorted position -> slot
  cuda::DeviceBuffer<int> bin_start_;         // [-] (kBins + 1)
  cuda::DeviceBuffer<float4> sorted_;         // [m, m, m, degC] (n) particles in (bin, id) order
  cuda::DeviceBuffer<float2> texels_;         // [-, degC] (resolution^3) density, temperature
  std::unique_ptr<cuda::CellSort> sort_;
  int resolution_ = 0;
  static constexpr int kPhases = 4;
  cudaEvent_t marks_[kPhases + 1] = {};  // phase boundaries on the stream (last_phases)
  enum HostPhase { kLaunch, kMap, kUnmap, kWait, kHostPhases };
  double host_ms_[kHostPhases] = {};           // [ms] the host's wall time in each, last build
  cudaGraphicsResource_t resource_ = nullptr;  // the registered GL texture
  long long texture_id_ = -1;
};

}  // namespace

std::unique_ptr<DeviceVolume> make_cuda_volume(const Simulation& sim, double support_radius,
                                               double spacing, double uniform_temperature) {
  return std::make_unique<CudaVolume>(sim, support_radius, spacing, uniform_temperature);
}

std::unique_ptr<DeviceVolume> make_device_volume(const Simulation& sim, double support_radius,
                                                 double spacing, double uniform_temperature) {
  if (!sim.device_state().on_device()) return nullptr;
  return make_cuda_volume(sim, support_radius, spacing, uniform_temperature);
}

}  // namespace gs::render
