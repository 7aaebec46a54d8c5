#pragma once
//! The one place that hands the model's state to the renderer: a new mesh or triangles at the
//! document's stage, the normals and heatmap values where they changed, the glyphs and overlays.

#include <vector>

#include "document.h"
#include "exercises.h"
#include "heatmap.h"
#include "link.h"
#include "messages.h"
#include "renderer.h"
#include "view.h"

class GpuSync {
public:
  explicit GpuSync(Renderer& renderer) : renderer_(renderer) {}
  //! The document's stage: the buffers of the mesh about to be shown (before it commits).
  void stage(const lab::Document& doc, const ddg::SurfaceMesh& next, const ddg::Vec3& origin,
             const ddg::TriangleChange* change);
  //! After a change: moved positions, and each changed vertex's attributes and glyphs in place (or
  //! all of them before the next draw).
  void apply(const lab::Document& doc, const lab::Change& change, const lab::View& view);
  //! Before a frame is drawn: whatever is out of date, uploaded whole (the heatmap's statistics too).
  void sync(const lab::Document& doc, lab::View& view, lab::Messages& messages);
  //! The glyphs, where they are shown and out of date; false out of memory (said).
  bool syncGlyphs(const lab::Document& doc, const lab::View& view, lab::Messages& messages);
  void setOverlay(const std::vector<lab::Segment>& segments, const ddg::Vec3& origin);
  void setFills(const std::vector<lab::FilledTriangle>& triangles, const ddg::Vec3& origin);

  bool attributesDirty = true, glyphsDirty = true;
  bool meshDirty = false;  //!< the mesh's buffers are to be uploaded whole (a change's lists were lost)
  //! Only the heatmap's statistics over the whole mesh are stale (the attributes were written in place).
  bool statisticsDirty = false;
  int glyphBuilds = 0;  //!< whole uploads of the glyphs (state(): the length slider causes none)
  double glyphMs = 0.0;

private:
  void uploadAttributes(const lab::Document& doc, lab::View& view);
  void uploadGlyphs(const lab::Document& doc, const lab::View& view);
  void updateAttributesOf(const lab::Document& doc, const std::vector<ddg::Index>& vertices, const lab::View& view);
  void updateGlyphsOf(const lab::Document& doc, const std::vector<ddg::Index>& vertices, const lab::View& view);
  Renderer& renderer_;
  std::vector<float> glyphData_;  // reused: a large mesh's glyphs are tens of megabytes
};
