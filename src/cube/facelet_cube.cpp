#include "bimanip/cube/facelet_cube.hpp"

#include <algorithm>
#include <cstdio>

namespace bimanip::cube {
namespace {

constexpr std::uint8_t at(Face face, int number) {
  return static_cast<std::uint8_t>(facelet_index(face, number));
}
constexpr Face U = Face::U, R = Face::R, F = Face::F, D = Face::D, L = Face::L, B = Face::B;

// Kociemba's facelets of each corner slot, clockwise starting from the U/D sticker, and the
// colours of each corner cubie in the same order.
constexpr std::array<std::array<std::uint8_t, 3>, kCorners> kCornerFacelet{{
    {at(U, 9), at(R, 1), at(F, 3)},
    {at(U, 7), at(F, 1), at(L, 3)},
    {at(U, 1), at(L, 1), at(B, 3)},
    {at(U, 3), at(B, 1), at(R, 3)},
    {at(D, 3), at(F, 9), at(R, 7)},
    {at(D, 1), at(L, 9), at(F, 7)},
    {at(D, 7), at(B, 9), at(L, 7)},
    {at(D, 9), at(R, 9), at(B, 7)},
}};
constexpr std::array<std::array<Face, 3>, kCorners> kCornerColour{
    {{U, R, F}, {U, F, L}, {U, L, B}, {U, B, R}, {D, F, R}, {D, L, F}, {D, B, L}, {D, R, B}}};

// Edge slots: the first facelet is the reference one (U/D, else F/B) for the flip.
constexpr std::array<std::array<std::uint8_t, 2>, kEdges> kEdgeFacelet{{
    {at(U, 6), at(R, 2)},
    {at(U, 8), at(F, 2)},
    {at(U, 4), at(L, 2)},
    {at(U, 2), at(B, 2)},
    {at(D, 6), at(R, 8)},
    {at(D, 2), at(F, 8)},
    {at(D, 4), at(L, 8)},
    {at(D, 8), at(B, 8)},
    {at(F, 6), at(R, 4)},
    {at(F, 4), at(L, 6)},
    {at(B, 6), at(L, 4)},
    {at(B, 4), at(R, 6)},
}};
constexpr std::array<std::array<Face, 2>, kEdges> kEdgeColour{{{U, R},
                                                               {U, F},
                                                               {U, L},
                                                               {U, B},
                                                               {D, R},
                                                               {D, F},
                                                               {D, L},
                                                               {D, B},
                                                               {F, R},
                                                               {F, L},
                                                               {B, L},
                                                               {B, R}}};

constexpr int idx(Face f) { return static_cast<int>(f); }
constexpr bool opposite(Face a, Face b) { return (idx(a) + 3) % 6 == idx(b); }

// Corner cubie by the two colours clockwise after its U/D colour (-1: none).
constexpr std::array<std::array<std::int8_t, 6>, 6> kCornerByColours = [] {
  std::array<std::array<std::int8_t, 6>, 6> t{};
  for (auto& row : t) row.fill(-1);
  for (int j = 0; j < kCorners; ++j)
    t[idx(kCornerColour[j][1])][idx(kCornerColour[j][2])] = static_cast<std::int8_t>(j);
  return t;
}();
// Edge cubie by its two colours in slot order: 2 * cubie + flip (-1: none).
constexpr std::array<std::array<std::int8_t, 6>, 6> kEdgeByColours = [] {
  std::array<std::array<std::int8_t, 6>, 6> t{};
  for (auto& row : t) row.fill(-1);
  for (int j = 0; j < kEdges; ++j) {
    t[idx(kEdgeColour[j][0])][idx(kEdgeColour[j][1])] = static_cast<std::int8_t>(2 * j);
    t[idx(kEdgeColour[j][1])][idx(kEdgeColour[j][0])] = static_cast<std::int8_t>(2 * j + 1);
  }
  return t;
}();

using Stickers = std::array<Face, kFacelets>;
// The letter the input used for each face's colour (the letter of its centre).
using Letters = std::array<char, kFaces>;

// ---- messages (built only when throwing) ----

std::string position(int index) {
  return "position " + std::to_string(index + 1) + " (" + facelet_name(index) + ")";
}

std::string describe_char(char ch) {
  const auto u = static_cast<unsigned char>(ch);
  if (ch == ' ') return "a space";
  if (ch == '\n') return "a newline";
  if (ch == '\r') return "a carriage return";
  if (ch == '\t') return "a tab";
  char buf[16];
  if (u < 0x20 || u >= 0x7f) {
    std::snprintf(buf, sizeof buf, "byte 0x%02X", u);
    return buf;
  }
  std::string s = "'" + std::string(1, ch) + "'";
  if (ch >= 'a' && ch <= 'z') s += " (lower case)";
  if (ch >= '0' && ch <= '9') s += " (a digit)";
  return s;
}

bool is_letter(char ch) { return ch >= 'A' && ch <= 'Z'; }

// "W G R" and, if the input does not use face letters, "(the colours of centres U F R)".
template <std::size_t N>
std::string colours(const std::array<Face, N>& faces, const Letters& letters) {
  std::string seen, named;
  for (std::size_t n = 0; n < N; ++n) {
    if (n > 0) seen += ' ', named += ' ';
    seen += letters[idx(faces[n])];
    named += face_letter(faces[n]);
  }
  return seen == named ? seen : seen + " (the colours of centres " + named + ")";
}

template <std::size_t N>
std::string facelet_names(const std::array<std::uint8_t, N>& facelets) {
  std::string s;
  for (std::size_t n = 0; n < N; ++n) s += (n > 0 ? " " : "") + facelet_name(facelets[n]);
  return s;
}

// Why stickers cannot share a cubie: equal colours, opposite colours, or (corners only) a
// mirrored order of three compatible colours.
template <std::size_t N>
std::string why_impossible(const std::array<Face, N>& faces, const Letters& letters) {
  for (std::size_t a = 0; a < N; ++a)
    for (std::size_t b = a + 1; b < N; ++b) {
      if (faces[a] == faces[b])
        return std::string("two stickers have the same colour ") + letters[idx(faces[a])];
      if (opposite(faces[a], faces[b]))
        return std::string("colours ") + letters[idx(faces[a])] + " and " + letters[idx(faces[b])] +
               " belong to opposite centres and never share a cubie";
    }
  return "they are a real corner's colours in mirror order (two stickers swapped)";
}

[[noreturn]] void wrong_length(std::string_view s) {
  std::string msg = "facelet string has " + std::to_string(s.size()) + " characters, must be " +
                    std::to_string(kFacelets);
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!is_letter(s[i])) {
      msg += " (character " + std::to_string(i + 1) + " is " + describe_char(s[i]) +
             "; write the 54 letters without separators)";
      break;
    }
  throw CubeError(CubeFault::WrongLength, msg);
}

[[noreturn]] void bad_character(std::string_view s, int i) {
  throw CubeError(CubeFault::BadCharacter, position(i) + " is " + describe_char(s[i]) +
                                               ": facelets must be upper-case letters A-Z");
}

[[noreturn]] void centres_not_distinct(std::string_view s, Face first, Face second) {
  throw CubeError(CubeFault::CentresNotDistinct,
                  "the six centres must have six distinct colours, but centre " +
                      facelet_name(centre_index(first)) + " (position " +
                      std::to_string(centre_index(first) + 1) + ") and centre " +
                      facelet_name(centre_index(second)) + " (position " +
                      std::to_string(centre_index(second) + 1) + ") are both " +
                      s[centre_index(second)]);
}

[[noreturn]] void unknown_colour(std::string_view s, int i, const Letters& letters) {
  std::string centres;
  for (char ch : letters) {
    if (!centres.empty()) centres += ' ';
    centres += ch;
  }
  throw CubeError(CubeFault::UnknownColour,
                  position(i) + " has colour " + s[i] +
                      ", which is no centre's colour (centres U5 R5 F5 D5 L5 B5 are " + centres +
                      ")");
}

[[noreturn]] void colour_count(const std::array<int, kFaces>& count, const Letters& letters) {
  std::string msg = "each colour must appear 9 times, but";
  bool first = true;
  for (int f = 0; f < kFaces; ++f) {
    if (count[f] == 9) continue;
    msg += std::string(first ? " " : ", ") + letters[f];
    if (letters[f] != face_letter(static_cast<Face>(f)))
      msg += std::string(" (centre ") + face_letter(static_cast<Face>(f)) + ")";
    msg += " appears " + std::to_string(count[f]) + (count[f] == 1 ? " time" : " times");
    first = false;
  }
  throw CubeError(CubeFault::ColourCount, msg);
}

template <std::size_t N>
std::string slot_description(std::string_view kind, std::string_view slot,
                             const std::array<std::uint8_t, N>& facelets) {
  return std::string(kind) + " " + std::string(slot) + " (stickers " + facelet_names(facelets) +
         ")";
}

[[noreturn]] void impossible_corner(int slot, const std::array<Face, 3>& faces,
                                    const Letters& letters) {
  throw CubeError(CubeFault::ImpossibleCorner,
                  slot_description("corner", corner_name(slot), kCornerFacelet[slot]) +
                      " has colours " + colours(faces, letters) + ": no corner cubie has them; " +
                      why_impossible(faces, letters));
}

[[noreturn]] void impossible_edge(int slot, const std::array<Face, 2>& faces,
                                  const Letters& letters) {
  throw CubeError(CubeFault::ImpossibleEdge,
                  slot_description("edge", edge_name(slot), kEdgeFacelet[slot]) + " has colours " +
                      colours(faces, letters) + ": no edge cubie has them; " +
                      why_impossible(faces, letters));
}

// Throws `fault` if one cubie sits in two slots of `perm`, naming both slots and the cubie
// that is therefore missing.
template <std::size_t N, std::size_t K>
void check_unique(const std::array<std::uint8_t, N>& perm, CubeFault fault, std::string_view kind,
                  std::string_view (*name)(int),
                  const std::array<std::array<Face, K>, N>& cubie_colours, const Letters& letters) {
  std::array<std::int8_t, N> slot_of;
  slot_of.fill(-1);
  for (std::size_t i = 0; i < N; ++i) {
    const int j = perm[i];
    if (slot_of[j] < 0) {
      slot_of[j] = static_cast<std::int8_t>(i);
      continue;
    }
    int missing = 0;
    while (std::find(perm.begin(), perm.end(), missing) != perm.end()) ++missing;
    throw CubeError(fault, std::string(kind) + " cubie " + std::string(name(j)) + " (colours " +
                               colours(cubie_colours[j], letters) + ") appears twice, in slots " +
                               std::string(name(slot_of[j])) + " and " +
                               std::string(name(static_cast<int>(i))) + "; cubie " +
                               std::string(name(missing)) + " is missing");
  }
}

template <std::size_t N>
std::string nonzero_list(const std::array<std::uint8_t, N>& orientation,
                         std::string_view (*name)(int), bool with_value) {
  std::string s;
  for (std::size_t i = 0; i < N; ++i) {
    if (orientation[i] == 0) continue;
    if (!s.empty()) s += ", ";
    s += name(static_cast<int>(i));
    if (with_value) s += (orientation[i] == 1 ? " +1" : " +2");
  }
  return s.empty() ? "none" : s;
}

[[noreturn]] void twisted_corner(const CubieCube& c, int sum) {
  throw CubeError(CubeFault::TwistedCorner, "corner twists sum to " + std::to_string(sum % 3) +
                                                " mod 3, must be 0: a corner is twisted in place " +
                                                (sum % 3 == 1 ? "clockwise" : "counter-clockwise") +
                                                " (twisted corners, clockwise twist: " +
                                                nonzero_list(c.co, corner_name, true) + ")");
}

[[noreturn]] void flipped_edge(const CubieCube& c, int sum) {
  throw CubeError(CubeFault::FlippedEdge,
                  "edge flips sum to 1 mod 2, must be 0: an edge is flipped in place (" +
                      std::to_string(sum) +
                      " flipped edges: " + nonzero_list(c.eo, edge_name, false) + ")");
}

template <std::size_t N>
std::string misplaced(const std::array<std::uint8_t, N>& perm, std::string_view (*name)(int)) {
  std::string s;
  for (std::size_t i = 0; i < N; ++i) {
    if (perm[i] == i) continue;
    if (!s.empty()) s += ", ";
    s += std::string(name(perm[i])) + " in " + std::string(name(static_cast<int>(i)));
  }
  return s.empty() ? "none" : s;
}

[[noreturn]] void parity(const CubieCube& c) {
  const auto odd = [](int p) { return p ? "odd" : "even"; };
  throw CubeError(
      CubeFault::Parity,
      std::string("corner permutation is ") + odd(c.corner_parity()) + " but edge permutation is " +
          odd(c.edge_parity()) + ": two cubies are swapped (misplaced corners: " +
          misplaced(c.cp, corner_name) + "; misplaced edges: " + misplaced(c.ep, edge_name) + ")");
}

// ---- the cubie checks, on stickers already relabelled to faces ----

CubieCube to_cubie(const Stickers& f, const Letters& letters) {
  std::array<int, kFaces> count{};
  for (Face x : f) ++count[idx(x)];
  for (int n : count)
    if (n != 9) colour_count(count, letters);

  CubieCube c;
  for (int i = 0; i < kCorners; ++i) {
    const auto& slot = kCornerFacelet[i];
    const std::array<Face, 3> faces{f[slot[0]], f[slot[1]], f[slot[2]]};
    int ori = 0;
    while (ori < 3 && faces[ori] != U && faces[ori] != D) ++ori;
    const int j =
        ori < 3 ? kCornerByColours[idx(faces[(ori + 1) % 3])][idx(faces[(ori + 2) % 3])] : -1;
    // The lookup alone accepts a second U/D sticker in the tail; the cubie's own colours decide.
    if (j < 0 || kCornerColour[j][0] != faces[ori]) impossible_corner(i, faces, letters);
    c.cp[i] = static_cast<std::uint8_t>(j);
    c.co[i] = static_cast<std::uint8_t>(ori);
  }
  for (int i = 0; i < kEdges; ++i) {
    const std::array<Face, 2> faces{f[kEdgeFacelet[i][0]], f[kEdgeFacelet[i][1]]};
    const int code = kEdgeByColours[idx(faces[0])][idx(faces[1])];
    if (code < 0) impossible_edge(i, faces, letters);
    c.ep[i] = static_cast<std::uint8_t>(code / 2);
    c.eo[i] = static_cast<std::uint8_t>(code % 2);
  }

  check_unique(c.cp, CubeFault::DuplicateCorner, "corner", corner_name, kCornerColour, letters);
  check_unique(c.ep, CubeFault::DuplicateEdge, "edge", edge_name, kEdgeColour, letters);

  int twist = 0, flip = 0;
  for (auto o : c.co) twist += o;
  for (auto o : c.eo) flip += o;
  if (twist % 3 != 0) twisted_corner(c, twist);
  if (flip % 2 != 0) flipped_edge(c, flip);
  if (c.corner_parity() != c.edge_parity()) parity(c);
  return c;
}

// Syntax and colour checks; fills the relabelled stickers and the letter of each face.
void relabel(std::string_view s, Stickers& stickers, Letters& letters) {
  if (s.size() != kFacelets) wrong_length(s);
  for (int i = 0; i < kFacelets; ++i)
    if (!is_letter(s[i])) bad_character(s, i);
  std::array<std::int8_t, 26> face_of_letter;
  face_of_letter.fill(-1);
  for (int f = 0; f < kFaces; ++f) {
    const char ch = s[centre_index(static_cast<Face>(f))];
    auto& slot = face_of_letter[static_cast<std::size_t>(ch - 'A')];
    if (slot >= 0) centres_not_distinct(s, static_cast<Face>(slot), static_cast<Face>(f));
    slot = static_cast<std::int8_t>(f);
    letters[f] = ch;
  }
  for (int i = 0; i < kFacelets; ++i) {
    const int f = face_of_letter[static_cast<std::size_t>(s[i] - 'A')];
    if (f < 0) unknown_colour(s, i, letters);
    stickers[i] = static_cast<Face>(f);
  }
}

// Writes the face letters of a cubie state into 54 chars (Kociemba's facelet construction).
void write_facelets(const CubieCube& c, std::array<char, kFacelets>& out) {
  for (int i = 0; i < kCorners; ++i)
    if (c.cp[i] >= kCorners || c.co[i] >= 3)
      throw std::invalid_argument("to_facelets: corner slot " + std::string(corner_name(i)) +
                                  " holds an invalid entry");
  for (int i = 0; i < kEdges; ++i)
    if (c.ep[i] >= kEdges || c.eo[i] >= 2)
      throw std::invalid_argument("to_facelets: edge slot " + std::string(edge_name(i)) +
                                  " holds an invalid entry");
  for (int f = 0; f < kFaces; ++f)
    out[centre_index(static_cast<Face>(f))] = face_letter(static_cast<Face>(f));
  for (int i = 0; i < kCorners; ++i)
    for (int n = 0; n < 3; ++n)
      out[kCornerFacelet[i][(n + c.co[i]) % 3]] = face_letter(kCornerColour[c.cp[i]][n]);
  for (int i = 0; i < kEdges; ++i)
    for (int n = 0; n < 2; ++n)
      out[kEdgeFacelet[i][(n + c.eo[i]) % 2]] = face_letter(kEdgeColour[c.ep[i]][n]);
}

}  // namespace

std::string facelet_name(int index) {
  if (index < 0 || index >= kFacelets) return "?";
  return std::string(1, face_letter(static_cast<Face>(index / 9))) + std::to_string(index % 9 + 1);
}

CubieCube parse_facelets(std::string_view facelets) {
  Stickers stickers;
  Letters letters;
  relabel(facelets, stickers, letters);
  return to_cubie(stickers, letters);
}

std::string to_facelets(const CubieCube& cube) { return std::string(FaceletCube(cube).str()); }

FaceletCube::FaceletCube(const CubieCube& cube) { write_facelets(cube, stickers_); }

FaceletCube FaceletCube::parse(std::string_view facelets) {
  parse_facelets(facelets);
  FaceletCube cube;
  std::copy(facelets.begin(), facelets.end(), cube.stickers_.begin());
  return cube;
}

void FaceletCube::permute(const std::array<std::uint8_t, kFacelets>& to) {
  std::array<char, kFacelets> moved;
  for (int i = 0; i < kFacelets; ++i) moved[to[i]] = stickers_[i];
  stickers_ = moved;
}

}  // namespace bimanip::cube
