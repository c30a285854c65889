#pragma once
// Colour resolution: 54 measured sticker colours -> the facelet string, with every sticker judged
// relative to the others and the whole reading constrained to a cube that can exist.
//
// Colours are compared in CIELAB against class means seeded by the six centre stickers (which name
// the faces; one centre never seen, weight 0, is seeded by the seen sticker farthest from the other
// five) and re-estimated from the reading itself (weighted: unseen stickers count for nothing), so
// an unknown white balance or light colour shifts all classes together. The reading is the valid
// cube (each corner and edge cubie of the centres' colour scheme exactly once, twist and flip sums
// zero, corner and edge permutation parities equal) that minimises the summed squared colour
// distance: an exact search over cubie placements (a dynamic programme over used-cubie sets)
// keeping the two best readings, so a runner-up that explains the colours about as well is reported
// as ambiguous instead of guessed.

#include <array>
#include <string>

namespace bimanip::vision {

// An 8-bit sRGB colour as measured (values 0..255, fractional means allowed).
using StickerRgb = std::array<double, 3>;
// The 54 sticker colours in facelet order: faces U, R, F, D, L, B, each row-major as in the net.
using CubeColours = std::array<StickerRgb, 54>;

enum class ReadingStatus { Ok, Ambiguous, Impossible };

struct ColourReading {
  ReadingStatus status = ReadingStatus::Impossible;
  std::string facelets;   // the best valid reading, URFDLB letters naming faces by their centre
  std::string runner_up;  // the second-best valid reading (empty if none within reach)
  // Log-likelihood of the best over the runner-up, with the colour noise estimated from the
  // reading.
  double margin = 0.0;
  double mean_distance = 0.0;  // mean CIELAB distance of a sticker to its class (ΔE-like units)
  std::string message;         // why it is ambiguous or impossible
};

struct ResolverOptions {
  // Weight of L* against a*, b*: shading and glare move lightness far more than hue.
  double lightness_weight = 0.5;
  // A runner-up within this log-likelihood of the best makes the reading ambiguous.
  double ambiguity_margin = 6.0;
  // Centres closer than this (CIELAB) cannot name two different faces.
  double min_centre_distance = 1.0;
  int max_iterations = 6;
  // Each face's colours divided by a gain fitted with the reading (its shading: a flat face is lit
  // alike all over, faces differ), channels at or above `saturated` left out of the fit. Faces
  // shot one per photo, or seen from two sides under one light, differ by 2x or more (synthetic
  // faces lit 0.15..1: without it 2 of 200 misread and 11 ambiguous, with it none).
  bool per_face_gain = true;
  double saturated = 250;
};

// How much each sticker's colour counts (0..1): a sticker partly hidden or seen only through a
// fitted grid counts less, and one of weight 0 is read from the cube's constraints alone.
using StickerWeights = std::array<double, 54>;

ColourReading resolve_colours(const CubeColours& rgb, const ResolverOptions& options = {});
ColourReading resolve_colours(const CubeColours& rgb, const StickerWeights& weights,
                              const ResolverOptions& options = {});

const char* to_string(ReadingStatus status);

}  // namespace bimanip::vision
