// An immutable, validated problem instance.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "tspcn/geometry.hpp"
#include "tspcn/target.hpp"

namespace tspcn {

/// Thrown for any input the library cannot accept; the message names the file and line.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The targets of one problem, numbered 0..size()-1. With a depot, target 0 is the depot.
/// The constructor validates: every shape fits the dimension (planar shapes in 2D, cones in 3D),
/// at least one target besides the depot, at most one depot (a point) and only at index 0. The
/// shapes validate their own data when they are made.
class Instance {
 public:
  Instance(std::vector<Target> targets, int dimension, std::string name = "instance");

  std::size_t size() const { return targets_.size(); }
  const Target& operator[](std::size_t i) const { return targets_[i]; }
  const std::vector<Target>& targets() const { return targets_; }
  int dimension() const { return dimension_; }
  bool has_depot() const { return has_depot_; }
  /// Number of disks (targets that are not the depot).
  std::size_t disk_count() const { return targets_.size() - (has_depot_ ? 1 : 0); }
  const std::string& name() const { return name_; }
  /// Length of the diagonal of the box holding every target: the instance's scale.
  double diameter() const { return diameter_; }

 private:
  std::vector<Target> targets_;
  int dimension_;
  bool has_depot_;
  std::string name_;
  double diameter_;
};

}  // namespace tspcn
