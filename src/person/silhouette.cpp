#include "bala/person/silhouette.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace bala {
namespace person {

cv::Mat drawSilhouette(const PosedBody& body, SilhouetteView view, const std::vector<SilhouetteMarker>& markers,
                       cv::Size size, double scale, const std::string& label) {
  cv::Mat image(size, CV_8UC3, cv::Scalar(235, 235, 235));
  const Eigen::Matrix3d r = body.base.linear();
  const Eigen::Vector3d forward = r.col(0), left = r.col(1);
  // Front: seen from in front (image right = the person's left); side: from the right.
  const Eigen::Vector3d right_axis = view == SilhouetteView::Front ? left : forward;
  const Eigen::Vector3d to_viewer = view == SilhouetteView::Front ? forward : Eigen::Vector3d(-left);
  const Eigen::Vector3d origin = body.base.translation();
  const double floor_y = size.height * 0.95;
  auto project = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d rel = p - origin;
    return cv::Point2d(size.width * 0.5 + rel.dot(right_axis) * scale, floor_y - rel.z() * scale);
  };
  cv::line(image, cv::Point(0, static_cast<int>(floor_y)), cv::Point(size.width, static_cast<int>(floor_y)),
           cv::Scalar(120, 120, 120), 1);
  // Painter's algorithm: far primitives first.
  std::vector<const Primitive*> order;
  for (const Primitive& p : body.primitives) order.push_back(&p);
  std::sort(order.begin(), order.end(), [&](const Primitive* a, const Primitive* b) {
    return a->pose.translation().dot(to_viewer) < b->pose.translation().dot(to_viewer);
  });
  const int shift = 4;  // sub-pixel drawing
  const double k = 1 << shift;
  for (const Primitive* p : order) {
    const double shade = 0.75 + 0.25 * std::clamp(0.5 + (p->pose.translation() - origin).dot(to_viewer) * 2.0, 0.0, 1.0);
    const cv::Scalar colour(255 * p->colour.b * shade, 255 * p->colour.g * shade, 255 * p->colour.r * shade);
    const int radius = std::max(1, static_cast<int>(std::lround(p->radius * scale * k)));
    if (p->shape == PrimitiveShape::Sphere) {
      const cv::Point2d c = project(p->pose.translation());
      cv::circle(image, cv::Point(std::lround(c.x * k), std::lround(c.y * k)), radius, colour, cv::FILLED, cv::LINE_AA, shift);
      continue;
    }
    const Eigen::Vector3d axis = p->pose.linear().col(2) * (0.5 * p->length);
    const cv::Point2d a = project(p->pose.translation() - axis), b = project(p->pose.translation() + axis);
    const cv::Point ia(std::lround(a.x * k), std::lround(a.y * k)), ib(std::lround(b.x * k), std::lround(b.y * k));
    // The hull of the two end circles: a quadrilateral plus the circles.
    const cv::Point2d d = b - a;
    const double len = std::hypot(d.x, d.y);
    if (len > 1e-6) {
      const cv::Point2d n(-d.y / len * p->radius * scale * k, d.x / len * p->radius * scale * k);
      const cv::Point quad[4] = {ia + cv::Point(std::lround(n.x), std::lround(n.y)),
                                 ib + cv::Point(std::lround(n.x), std::lround(n.y)),
                                 ib - cv::Point(std::lround(n.x), std::lround(n.y)),
                                 ia - cv::Point(std::lround(n.x), std::lround(n.y))};
      cv::fillConvexPoly(image, quad, 4, colour, cv::LINE_AA, shift);
    }
    cv::circle(image, ia, radius, colour, cv::FILLED, cv::LINE_AA, shift);
    cv::circle(image, ib, radius, colour, cv::FILLED, cv::LINE_AA, shift);
  }
  for (const SilhouetteMarker& m : markers) {
    const cv::Point2d c = project(m.position);
    cv::circle(image, cv::Point(std::lround(c.x), std::lround(c.y)), 4, m.colour, cv::FILLED, cv::LINE_AA);
  }
  if (!label.empty())
    cv::putText(image, label, cv::Point(6, 18), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  return image;
}

}  // namespace person
}  // namespace bala
