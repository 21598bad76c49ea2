// Orthographic silhouettes of the person's primitives (front and side, in the person's own
// heading frame) with markers for world anchors: a debugging view to check that poses look
// human. The stand-in's renderer draws the real frames.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "bala/person/body_model.h"

namespace bala {
namespace person {

struct SilhouetteMarker {
  Eigen::Vector3d position;  // world
  cv::Scalar colour;         // BGR
};

enum class SilhouetteView { Front, Side };

// Draws the body (and markers) into a BGR image of `size`, `scale` pixels per metre, centred
// on the person's base; the floor is 5 % above the bottom edge.
cv::Mat drawSilhouette(const PosedBody& body, SilhouetteView view, const std::vector<SilhouetteMarker>& markers,
                       cv::Size size, double scale, const std::string& label);

}  // namespace person
}  // namespace bala
