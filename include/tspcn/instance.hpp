// An immutable, validated problem instance.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "tspcn/geometry.hpp"
#include "tspcn/route.hpp"
#include "tspcn/target.hpp"

namespace tspcn {

/// Thrown for any input the library cannot accept; the message names the file and line.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The targets of one problem, numbered 0..size()-1, and its route model. A closed route may
/// have a depot (target 0); an open one (`open`) a fixed start (target 0) and a fixed end (the
/// last target given); when an end is free, the constructor appends the free-end node F (see
/// route.hpp), which is then the last target. The constructor validates: every shape fits the
/// dimension (planar shapes in 2D, cones in 3D), at least one stop, the route's points are points
/// in their places, a depot only on a closed route and a start or end only on an open one. The
/// shapes validate their own data when they are made.
class Instance {
 public:
  Instance(std::vector<Target> targets, int dimension, std::string name = "instance",
           bool open = false);

  std::size_t size() const { return targets_.size(); }
  const Target& operator[](std::size_t i) const { return targets_[i]; }
  const std::vector<Target>& targets() const { return targets_; }
  int dimension() const { return dimension_; }
  bool has_depot() const { return has_depot_; }
  const Route& route() const { return route_; }
  /// Number of stops (targets to visit: not the depot, start, end or F).
  std::size_t disk_count() const { return stop_count_; }
  /// The id of the first stop: 1 when target 0 is a depot or start, else 0 (stops are numbered
  /// consecutively from there).
  int first_stop() const { return targets_.empty() || targets_[0].is_stop() ? 0 : 1; }
  const std::string& name() const { return name_; }
  /// Length of the diagonal of the box holding every target: the instance's scale.
  double diameter() const { return diameter_; }

 private:
  std::vector<Target> targets_;
  int dimension_;
  bool has_depot_;
  std::size_t stop_count_ = 0;
  Route route_;
  std::string name_;
  double diameter_;
};

}  // namespace tspcn
