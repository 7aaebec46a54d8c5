#pragma once
// Orbit camera as polyscope users expect: orbit about a centre, pan in the view plane, zoom by wheel.

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

struct OrbitCamera {
  static constexpr float kMaxPitch = 1.55f;  //!< radians: short of the poles, where lookAt's up vector fails
  glm::vec3 target{0.0f};
  float distance = 3.0f, yaw = 0.6f, pitch = 0.35f;
  float sceneRadius = 1.0f;  //!< sets the near and far planes and the pan speed

  void reset(float radius) {
    sceneRadius = radius;
    target = glm::vec3(0.0f);
    distance = 3.2f * radius;
    yaw = 0.6f;
    pitch = 0.35f;
  }
  glm::vec3 eye() const {
    return target +
           distance * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  }
  glm::mat4 view() const { return glm::lookAt(eye(), target, glm::vec3(0, 1, 0)); }
  glm::mat4 projection(float aspect) const {
    return glm::perspective(glm::radians(45.0f), aspect, std::max(distance - 4.0f * sceneRadius, distance * 0.01f),
                            distance + 4.0f * sceneRadius);
  }
  void orbit(float dx, float dy) {  // pixels
    yaw -= dx * 0.008f;
    pitch = std::clamp(pitch + dy * 0.008f, -kMaxPitch, kMaxPitch);
  }
  void pan(float dx, float dy, float viewportHeight) {
    const glm::mat4 v = view();
    const glm::vec3 right(v[0][0], v[1][0], v[2][0]), up(v[0][1], v[1][1], v[2][1]);
    const float perPixel = 2.0f * distance * std::tan(glm::radians(22.5f)) / viewportHeight;
    target += (-dx * right + dy * up) * perPixel;
  }
  //! d within the distances zooming reaches: 0.05 to 50 scene radii.
  float zoomable(float d) const { return std::clamp(d, sceneRadius * 0.05f, sceneRadius * 50.0f); }
  //! Closer by `factor` (a pinch's spread ratio), within the distances zooming reaches.
  void dolly(float factor) { distance = zoomable(distance / factor); }
  //! A view as a link gives it (finite numbers), held to the limits orbiting and zooming keep: a
  //! pitch short of the poles (lookAt's up vector), a distance zooming reaches, and a
  //! target within 10^4 scene radii (in floats, eye − target rounds to zero, and lookAt gives NaN,
  //! once the target is 2^24 distances away).
  void set(float yaw_, float pitch_, float distance_, const glm::vec3& target_) {
    yaw = yaw_;
    pitch = std::clamp(pitch_, -kMaxPitch, kMaxPitch);
    distance = zoomable(distance_);
    target = glm::clamp(target_, glm::vec3(-1e4f * sceneRadius), glm::vec3(1e4f * sceneRadius));
  }
  void zoom(float wheel) { dolly(std::exp(0.12f * wheel)); }  // wheel in notches, up positive
};
