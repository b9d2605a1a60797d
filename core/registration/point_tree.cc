#include "core/registration/point_tree.h"

#include <nanoflann.hpp>

namespace colorscan::core {
namespace {

struct Points {
  std::vector<Eigen::Vector3f> p;
  std::size_t kdtree_get_point_count() const { return p.size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return p[i][dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Points>, Points, 3,
                                                 std::uint32_t>;

}  // namespace

struct PointTree::Impl {
  Points points;
  std::unique_ptr<Tree> tree;
};

PointTree::PointTree(std::vector<Eigen::Vector3f> points_mm) : impl_(std::make_unique<Impl>()) {
  impl_->points.p = std::move(points_mm);
  impl_->tree = std::make_unique<Tree>(3, impl_->points, nanoflann::KDTreeSingleIndexAdaptorParams(12));
  if (!impl_->points.p.empty()) impl_->tree->buildIndex();
}

PointTree::~PointTree() = default;
PointTree::PointTree(PointTree&&) noexcept = default;
PointTree& PointTree::operator=(PointTree&&) noexcept = default;

std::size_t PointTree::size() const { return impl_->points.p.size(); }
const std::vector<Eigen::Vector3f>& PointTree::points() const { return impl_->points.p; }

std::int32_t PointTree::Nearest(const Eigen::Vector3f& query_mm, float* distance_sq_mm2) const {
  if (impl_->points.p.empty()) return -1;
  std::uint32_t index = 0;
  float d2 = 0;
  impl_->tree->knnSearch(query_mm.data(), 1, &index, &d2);
  if (distance_sq_mm2) *distance_sq_mm2 = d2;
  return static_cast<std::int32_t>(index);
}

void PointTree::Knn(const Eigen::Vector3f& query_mm, int k, std::vector<std::int32_t>* indices,
                    std::vector<float>* distances_sq_mm2) const {
  const std::size_t want = std::min<std::size_t>(std::size_t(std::max(k, 0)), impl_->points.p.size());
  std::vector<std::uint32_t> found(want);
  std::vector<float> d2(want);
  const std::size_t n = want ? impl_->tree->knnSearch(query_mm.data(), want, found.data(), d2.data()) : 0;
  indices->assign(found.begin(), found.begin() + n);
  if (distances_sq_mm2) distances_sq_mm2->assign(d2.begin(), d2.begin() + n);
}

void PointTree::Radius(const Eigen::Vector3f& query_mm, float radius_mm, std::vector<std::int32_t>* indices) const {
  indices->clear();
  if (impl_->points.p.empty()) return;
  std::vector<std::pair<std::uint32_t, float>> found;
  impl_->tree->radiusSearch(query_mm.data(), radius_mm * radius_mm, found, nanoflann::SearchParams(32, 0, false));
  indices->reserve(found.size());
  for (const auto& f : found) indices->push_back(static_cast<std::int32_t>(f.first));
}

}  // namespace colorscan::core
