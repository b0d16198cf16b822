#include "solver/gas/face_layout.hpp"

namespace cfddem::gas {

FaceLayout::FaceLayout(const Index3& cells, int a) : axis(a), dims(cells), size(0), stride{1, 0, 0} {
  dims[a] += 1;
  stride[1] = static_cast<std::size_t>(dims[0]);
  stride[2] = stride[1] * static_cast<std::size_t>(dims[1]);
  size = stride[2] * static_cast<std::size_t>(dims[2]);
}

}  // namespace cfddem::gas
