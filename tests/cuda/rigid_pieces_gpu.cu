#include "tests/cuda/rigid_pieces_gpu.h"

#include "core/cuda/compiled_once.h"
#include "core/cuda/cuda_executor.h"
#include "core/cuda/cuda_handles.h"
#include "core/cuda/device.h"
#include "core/cuda/device_buffer.h"
#include "core/cuda/device_particles.h"
#include "core/cuda/pair_sort.h"

namespace gs::test {

namespace {

void set_slots(cuda::CudaExecutor& exec, int* slot, int n) {
  exec.launch(n, [=] __device__(int i) { slot[i] = i; });
}

std::vector<float> download(const float* device, int n, cudaStream_t stream) {
  std::vector<float> host(static_cast<std::size_t>(n));
  GS_CUDA_CHECK(cudaMemcpyAsync(host.data(), device, host.size() * sizeof(float),
                                cudaMemcpyDeviceToHost, stream));
  return host;
}

}  // namespace

RigidGpuResult gpu_rigid_pieces(const ParticleView<float>& p, const NeighborView<float>& nb,
                                const std::vector<int>& rigid, const StepParams<float>& sp,
                                bool move) {
  using namespace cuda;
  const int n = p.n;
  const DeviceInfo device = require_device();
  Stream stream;
  CudaExecutor exec(stream.get(), device.multiprocessors);
  PairSort sort(n, rigid_key_bits(n));
  exec.set_pair_sort(&sort);
  DeviceParticles<float> particles(n, {true, true, true, true}, true);
  const ParticleView<float> dp = particles.view();
  copy_fields(dp, p, cudaMemcpyHostToDevice, stream.get());
  const std::size_t entries = static_cast<std::size_t>(n) * nb.capacity;
  DeviceBuffer<int> list(entries), count(static_cast<std::size_t>(n));
  list.upload(nb.list, entries, stream.get());
  count.upload(nb.count, count.size(), stream.get());
  NeighborView<float> dnb = nb;
  dnb.list = list.data();
  dnb.count = count.data();
  dnb.grid.cell_start = nullptr;  // never read: no list overflows
  DeviceBuffer<int> scratch(rigid.size()), keys(3 * static_cast<std::size_t>(n));
  scratch.upload(rigid.data(), rigid.size(), stream.get());
  RigidBuffers r = rigid_buffers(scratch.data(), n);
  r.key = keys.data();
  r.key_sorted = r.key + n;
  r.slot = r.key_sorted + n;
  set_slots(exec, r.slot, n);
  label_rigid_pieces_compiled(exec, r, dp, dnb);
  if (move) move_rigid_pieces_compiled(exec, r, dp, sp);
  RigidGpuResult out;
  out.scratch.resize(rigid.size());
  scratch.download(out.scratch.data(), out.scratch.size(), stream.get());
  out.x = download(dp.x, n, stream.get());
  out.y = download(dp.y, n, stream.get());
  out.z = download(dp.z, n, stream.get());
  out.vx = download(dp.vx, n, stream.get());
  out.vy = download(dp.vy, n, stream.get());
  out.vz = download(dp.vz, n, stream.get());
  GS_CUDA_CHECK(cudaStreamSynchronize(stream.get()));
  return out;
}

}  // namespace gs::test
