#include "io/dump_space.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace gs {

std::size_t frame_reserve_bytes(const Snapshot& s) {
  std::size_t data = s.tool_state.size() * sizeof(double);
  for (const SnapshotField& f : s.fields)
    data += f.f32.size() * sizeof(float) + f.f64.size() * sizeof(double) +
            f.u32.size() * sizeof(std::uint32_t);
  // Object headers, attributes and group indexes of a frame take a few KiB; HDF5 may also move a
  // grown index to the end of the file.
  return 2 * data + (std::size_t{64} << 10);
}

std::string reserve_frame_space(hid_t file, const Snapshot& s) {
  void* handle = nullptr;
  haddr_t eoa = 0;
  if (H5Fget_vfd_handle(file, H5P_DEFAULT, &handle) < 0 || H5Fget_eoa(file, &eoa) < 0) {
    H5Eclear2(H5E_DEFAULT);
    return "cannot find the end of the file to reserve space for the next frame";
  }
  const int fd = *static_cast<int*>(handle);
  const auto want = static_cast<off_t>(frame_reserve_bytes(s));
  int result = 0;
  do {
    // From the end of the data: space already reserved there is not taken twice.
    result = ::fallocate(fd, 0, static_cast<off_t>(eoa), want);
  } while (result != 0 && errno == EINTR);
  if (result == 0 || errno == EOPNOTSUPP) return "";
  return "no space for the next frame (" + std::to_string(want) +
         " bytes): " + std::strerror(errno);
}

herr_t close_releasing_reserve(hid_t file, const std::string& path) {
  haddr_t eoa = 0;
  const bool known = H5Fflush(file, H5F_SCOPE_GLOBAL) >= 0 && H5Fget_eoa(file, &eoa) >= 0;
  const herr_t status = H5Fclose(file);
  struct stat info {};
  if (status >= 0 && known && ::stat(path.c_str(), &info) == 0 &&
      static_cast<haddr_t>(info.st_size) > eoa) {
    // A reserve left in place costs only space; the file reads the same.
    [[maybe_unused]] const int trimmed = ::truncate(path.c_str(), static_cast<off_t>(eoa));
  }
  return status;
}

}  // namespace gs
