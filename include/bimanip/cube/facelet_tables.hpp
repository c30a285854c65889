#pragma once
// Where each corner and edge cubie shows its stickers in the facelet string (URFDLB, each face
// row-major as in the usual net), in Kociemba's conventions: for code that prices or draws
// stickers cubie by cubie (the colour resolver in vision/). The same tables as facelet_cube.cpp.

#include <array>
#include <cstdint>

#include "bimanip/cube/cubie_cube.hpp"
#include "bimanip/cube/facelet_cube.hpp"

namespace bimanip::cube::facelet_tables {

// Facelets of each corner slot, clockwise starting from its U/D sticker.
inline constexpr std::array<std::array<std::uint8_t, 3>, kCorners> kCornerFacelet{{
    {facelet_index(Face::U, 9), facelet_index(Face::R, 1), facelet_index(Face::F, 3)},
    {facelet_index(Face::U, 7), facelet_index(Face::F, 1), facelet_index(Face::L, 3)},
    {facelet_index(Face::U, 1), facelet_index(Face::L, 1), facelet_index(Face::B, 3)},
    {facelet_index(Face::U, 3), facelet_index(Face::B, 1), facelet_index(Face::R, 3)},
    {facelet_index(Face::D, 3), facelet_index(Face::F, 9), facelet_index(Face::R, 7)},
    {facelet_index(Face::D, 1), facelet_index(Face::L, 9), facelet_index(Face::F, 7)},
    {facelet_index(Face::D, 7), facelet_index(Face::B, 9), facelet_index(Face::L, 7)},
    {facelet_index(Face::D, 9), facelet_index(Face::R, 9), facelet_index(Face::B, 7)},
}};
// Colours of each corner cubie in the same order.
inline constexpr std::array<std::array<Face, 3>, kCorners> kCornerColour{{
    {Face::U, Face::R, Face::F},
    {Face::U, Face::F, Face::L},
    {Face::U, Face::L, Face::B},
    {Face::U, Face::B, Face::R},
    {Face::D, Face::F, Face::R},
    {Face::D, Face::L, Face::F},
    {Face::D, Face::B, Face::L},
    {Face::D, Face::R, Face::B},
}};

// Facelets of each edge slot; the first is the reference one (U/D, else F/B) for the flip.
inline constexpr std::array<std::array<std::uint8_t, 2>, kEdges> kEdgeFacelet{{
    {facelet_index(Face::U, 6), facelet_index(Face::R, 2)},
    {facelet_index(Face::U, 8), facelet_index(Face::F, 2)},
    {facelet_index(Face::U, 4), facelet_index(Face::L, 2)},
    {facelet_index(Face::U, 2), facelet_index(Face::B, 2)},
    {facelet_index(Face::D, 6), facelet_index(Face::R, 8)},
    {facelet_index(Face::D, 2), facelet_index(Face::F, 8)},
    {facelet_index(Face::D, 4), facelet_index(Face::L, 8)},
    {facelet_index(Face::D, 8), facelet_index(Face::B, 8)},
    {facelet_index(Face::F, 6), facelet_index(Face::R, 4)},
    {facelet_index(Face::F, 4), facelet_index(Face::L, 6)},
    {facelet_index(Face::B, 6), facelet_index(Face::L, 4)},
    {facelet_index(Face::B, 4), facelet_index(Face::R, 6)},
}};
// Colours of each edge cubie in the same order.
inline constexpr std::array<std::array<Face, 2>, kEdges> kEdgeColour{{
    {Face::U, Face::R},
    {Face::U, Face::F},
    {Face::U, Face::L},
    {Face::U, Face::B},
    {Face::D, Face::R},
    {Face::D, Face::F},
    {Face::D, Face::L},
    {Face::D, Face::B},
    {Face::F, Face::R},
    {Face::F, Face::L},
    {Face::B, Face::L},
    {Face::B, Face::R},
}};

}  // namespace bimanip::cube::facelet_tables
