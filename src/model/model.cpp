#include "model/model.hpp"

#include <stdexcept>

namespace footbench {
namespace {
template <typename V>
int find_by_name(const V& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}
int require(int index, const std::string& what, const std::string& name, const std::string& file) {
  if (index < 0) throw std::out_of_range(file + ": model has no " + what + " '" + name + "'");
  return index;
}
}  // namespace

std::vector<TransformAxis> standard_joint_transform(const Joint& j) {
  auto axis = [](bool rotation, const Vec3& a, int coordinate) {
    TransformAxis t;
    t.is_rotation = rotation;
    t.axis = a;
    t.coordinate = coordinate;
    t.function = ScalarFunction::linear(1.0, 0.0);
    return t;
  };
  const auto& c = j.coordinates;
  switch (j.type) {
    case JointType::kWeld:
      return {};
    case JointType::kPin:
      return {axis(true, j.axis, c.at(0))};
    case JointType::kRig6:  // tilt, list, rotation, tx, ty, tz
      return {axis(false, Vec3::UnitX(), c.at(3)), axis(false, Vec3::UnitY(), c.at(4)),
              axis(false, Vec3::UnitZ(), c.at(5)), axis(true, Vec3::UnitZ(), c.at(0)),
              axis(true, Vec3::UnitX(), c.at(1)),  axis(true, Vec3::UnitY(), c.at(2))};
    case JointType::kPlanar:  // rz, tx, ty
      return {axis(false, Vec3::UnitX(), c.at(1)), axis(false, Vec3::UnitY(), c.at(2)),
              axis(true, Vec3::UnitZ(), c.at(0))};
    case JointType::kCustom:
      return j.transform;
  }
  return {};
}

int Model::body_index(const std::string& n) const { return find_by_name(bodies, n); }
int Model::coordinate_index(const std::string& n) const { return find_by_name(coordinates, n); }
int Model::station_index(const std::string& n) const { return find_by_name(stations, n); }
int Model::muscle_index(const std::string& n) const { return find_by_name(muscles, n); }
int Model::cylinder_index(const std::string& n) const { return find_by_name(cylinders, n); }
int Model::actuator_index(const std::string& n) const { return find_by_name(actuators, n); }
int Model::require_body(const std::string& n) const {
  return require(body_index(n), "body", n, file);
}
int Model::require_coordinate(const std::string& n) const {
  return require(coordinate_index(n), "coordinate", n, file);
}
int Model::require_station(const std::string& n) const {
  return require(station_index(n), "station", n, file);
}

}  // namespace footbench
