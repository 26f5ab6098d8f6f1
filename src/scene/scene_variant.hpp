#pragma once
// A scene read with some of its keys set to other values: the panels and curves of a figure
// ([figure.vary]) and the jobs of a sweep. Each value is put into the scene's TOML document
// before the scene is read, so it passes exactly the validation it would written in the file,
// and a refusal points at the line where the value was written. toml++ stays in .cpp files.
#include <memory>
#include <string>
#include <vector>

namespace toptrace::scene {

class SceneVariant {
 public:
  struct Impl;  // the dotted keys and their TOML values (scene/scene_variant_impl.hpp)

  SceneVariant();  // changes nothing
  explicit SceneVariant(std::shared_ptr<const Impl> impl);
  ~SceneVariant();
  SceneVariant(const SceneVariant&);
  SceneVariant& operator=(const SceneVariant&);

  bool empty() const;
  // The dotted keys set, in the order given: "initial.psi_dot", ...
  std::vector<std::string> keys() const;
  // "initial.psi_dot = \"10 rev/s\", body.cone.height = 0.03": for titles, lists and messages.
  std::string describe() const;
  // The values alone, strings unquoted: "10 rev/s, 0.03", for legends.
  std::string values() const;
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

}  // namespace toptrace::scene
