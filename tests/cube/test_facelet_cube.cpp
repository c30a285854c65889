#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <utility>

#include "allocation_counter.hpp"
#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/cube/move.hpp"
#include "bimanip/cube/random_cube.hpp"

namespace bimanip::cube {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kSolved = "UUUUUUUUURRRRRRRRRFFFFFFFFFDDDDDDDDDLLLLLLLLLBBBBBBBBB";

int at(Face f, int n) { return facelet_index(f, n); }

// The same stickers in colour letters: white up, red right, green front, yellow, orange, blue.
std::string recoloured(std::string s) {
  for (char& ch : s) ch = "WRGYOB"[std::string_view("URFDLB").find(ch)];
  return s;
}

// Parses `s` expecting `fault`; returns the message so the test can check it names the place.
std::string fault_message(const std::string& s, CubeFault fault) {
  try {
    parse_facelets(s);
  } catch (const CubeError& e) {
    EXPECT_EQ(e.fault(), fault) << fault_name(e.fault()) << ": " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "accepted " << s;
  return {};
}

std::string swapped(std::string s, int a, int b) {
  std::swap(s[static_cast<std::size_t>(a)], s[static_cast<std::size_t>(b)]);
  return s;
}

TEST(FaceletCube, NamesAndIndices) {
  EXPECT_EQ(facelet_index(Face::R, 4), 12);
  EXPECT_EQ(facelet_name(12), "R4");
  EXPECT_EQ(facelet_name(0), "U1");
  EXPECT_EQ(facelet_name(53), "B9");
  EXPECT_EQ(centre_index(Face::D), 31);
}

TEST(FaceletCube, SolvedStringIsSolvedCube) {
  EXPECT_TRUE(parse_facelets(kSolved).is_solved());
  EXPECT_EQ(to_facelets(CubieCube{}), kSolved);
  EXPECT_EQ(FaceletCube().str(), kSolved);
}

TEST(FaceletCube, KnownStateMatchesKociembaConvention) {
  // R applied to solved, as printed by Kociemba's reference implementation.
  CubieCube c;
  apply_face_turn(c, Face::R, 1);
  EXPECT_EQ(to_facelets(c), "UUFUUFUUFRRRRRRRRRFFDFFDFFDDDBDDBDDBLLLLLLLLLUBBUBBUBB");
}

TEST(FaceletCube, RoundTripsRandomCubes) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 500; ++i) {
    const CubieCube c = random_cube(rng);
    EXPECT_EQ(parse_facelets(to_facelets(c)), c) << to_facelets(c);
  }
}

TEST(FaceletCube, ColourLettersAreRelabelledThroughTheCentres) {
  // The same random cube written with colour letters (white up, green front).
  const CubieCube c = random_cube(std::uint64_t{11});
  const std::string colours = recoloured(to_facelets(c));
  EXPECT_EQ(parse_facelets(colours), c);
  const FaceletCube kept = FaceletCube::parse(colours);
  EXPECT_EQ(kept.str(), colours);  // FaceletCube keeps the input's letters
  EXPECT_EQ(kept.to_cubie(), c);
}

TEST(FaceletCube, RotatedCentresNameTheFaces) {
  // Stickers after a slice move are read with the centres where they now are: M is R L' x',
  // and the rotation x' is invisible once centres name the faces.
  FaceletCube m;
  apply_moves(m, parse_moves("M"));
  CubieCube rl;
  apply_moves(rl, parse_moves("R L'"));
  EXPECT_EQ(m.to_cubie(), rl);
  FaceletCube rot;
  apply_moves(rot, parse_moves("x y2 z'"));
  EXPECT_NE(rot.str(), kSolved);
  EXPECT_TRUE(rot.to_cubie().is_solved());
}

// ---- one test per fault kind: the kind and the place named ----

TEST(FaceletFault, WrongLength) {
  EXPECT_THAT(fault_message(kSolved.substr(0, 53), CubeFault::WrongLength),
              AllOf(HasSubstr("53 characters"), HasSubstr("54")));
  EXPECT_THAT(fault_message("", CubeFault::WrongLength), HasSubstr("0 characters"));
  // A trailing newline is not stripped silently: the message says where it is.
  EXPECT_THAT(fault_message(kSolved + "\n", CubeFault::WrongLength),
              AllOf(HasSubstr("55 characters"), HasSubstr("character 55 is a newline")));
  EXPECT_THAT(fault_message("UUU UUUUUU" + kSolved.substr(9), CubeFault::WrongLength),
              HasSubstr("character 4 is a space"));
}

TEST(FaceletFault, BadCharacter) {
  std::string s = kSolved;
  s[static_cast<std::size_t>(at(Face::R, 4))] = 'r';
  EXPECT_THAT(fault_message(s, CubeFault::BadCharacter),
              AllOf(HasSubstr("position 13 (R4)"), HasSubstr("'r' (lower case)")));
  s = kSolved;
  s[9] = ' ';
  EXPECT_THAT(fault_message(s, CubeFault::BadCharacter), HasSubstr("position 10 (R1) is a space"));
  s = kSolved;
  s[53] = '7';
  EXPECT_THAT(fault_message(s, CubeFault::BadCharacter), HasSubstr("position 54 (B9) is '7'"));
  s = kSolved;
  s[0] = '\xC3';
  EXPECT_THAT(fault_message(s, CubeFault::BadCharacter), HasSubstr("byte 0xC3"));
}

TEST(FaceletFault, CentresNotDistinct) {
  std::string s = kSolved;
  s[static_cast<std::size_t>(centre_index(Face::F))] = 'U';
  EXPECT_THAT(
      fault_message(s, CubeFault::CentresNotDistinct),
      AllOf(HasSubstr("U5 (position 5)"), HasSubstr("F5 (position 23)"), HasSubstr("both U")));
}

TEST(FaceletFault, UnknownColour) {
  std::string s = kSolved;
  s[static_cast<std::size_t>(at(Face::L, 2))] = 'X';
  EXPECT_THAT(fault_message(s, CubeFault::UnknownColour),
              AllOf(HasSubstr("position 38 (L2)"), HasSubstr("colour X"),
                    HasSubstr("centres U5 R5 F5 D5 L5 B5 are U R F D L B")));
}

TEST(FaceletFault, ColourCount) {
  std::string s = kSolved;
  s[0] = 'R';
  EXPECT_THAT(fault_message(s, CubeFault::ColourCount),
              AllOf(HasSubstr("U appears 8 times"), HasSubstr("R appears 10 times")));
}

TEST(FaceletFault, ImpossibleCornerMirrored) {
  // Two stickers of the URF corner swapped: the right colours in mirror order.
  EXPECT_THAT(
      fault_message(swapped(kSolved, at(Face::U, 9), at(Face::R, 1)), CubeFault::ImpossibleCorner),
      AllOf(HasSubstr("corner URF (stickers U9 R1 F3)"), HasSubstr("colours R U F"),
            HasSubstr("mirror")));
}

TEST(FaceletFault, ImpossibleCornerSameColourTwice) {
  EXPECT_THAT(
      fault_message(swapped(kSolved, at(Face::U, 9), at(Face::R, 2)), CubeFault::ImpossibleCorner),
      AllOf(HasSubstr("corner URF"), HasSubstr("colours R R F"), HasSubstr("same colour R")));
}

TEST(FaceletFault, ImpossibleCornerNamesColourLetters) {
  const std::string s = recoloured(swapped(kSolved, at(Face::D, 3), at(Face::F, 9)));  // DFR
  EXPECT_THAT(fault_message(s, CubeFault::ImpossibleCorner),
              AllOf(HasSubstr("corner DFR (stickers D3 F9 R7)"), HasSubstr("colours G Y R"),
                    HasSubstr("the colours of centres F D R")));
}

TEST(FaceletFault, ImpossibleEdge) {
  // F2 and D2 exchanged: edge UF shows two opposite colours.
  EXPECT_THAT(
      fault_message(swapped(kSolved, at(Face::F, 2), at(Face::D, 2)), CubeFault::ImpossibleEdge),
      AllOf(HasSubstr("edge UF (stickers U8 F2)"), HasSubstr("colours U D"),
            HasSubstr("opposite")));
}

TEST(FaceletFault, DuplicateCorner) {
  CubieCube c;
  c.cp[UFL] = URF;  // URF twice, UFL gone: R gains a sticker, L loses one ...
  c.ep[UR] = UL;    // ... which this edge gives back, so the colour counts stay 9.
  EXPECT_THAT(fault_message(to_facelets(c), CubeFault::DuplicateCorner),
              AllOf(HasSubstr("corner cubie URF"), HasSubstr("slots URF and UFL"),
                    HasSubstr("UFL is missing")));
}

TEST(FaceletFault, DuplicateEdge) {
  CubieCube c;
  c.ep[UR] = UL;
  c.ep[FL] = FR;
  EXPECT_THAT(
      fault_message(to_facelets(c), CubeFault::DuplicateEdge),
      AllOf(HasSubstr("edge cubie UL"), HasSubstr("slots UR and UL"), HasSubstr("UR is missing")));
}

TEST(FaceletFault, TwistedCorner) {
  CubieCube c;
  c.co[DBL] = 2;
  EXPECT_THAT(fault_message(to_facelets(c), CubeFault::TwistedCorner),
              AllOf(HasSubstr("sum to 2 mod 3"), HasSubstr("DBL +2")));
}

TEST(FaceletFault, FlippedEdge) {
  CubieCube c;
  c.eo[BR] = 1;
  EXPECT_THAT(fault_message(to_facelets(c), CubeFault::FlippedEdge),
              AllOf(HasSubstr("sum to 1 mod 2"), HasSubstr("flipped edges: BR")));
}

TEST(FaceletFault, Parity) {
  // UF and UB exchanged: every cubie is real, but one swap is impossible.
  const std::string s =
      swapped(swapped(kSolved, at(Face::F, 2), at(Face::B, 2)), at(Face::U, 8), at(Face::U, 2));
  EXPECT_THAT(fault_message(s, CubeFault::Parity),
              AllOf(HasSubstr("corner permutation is even"), HasSubstr("edge permutation is odd"),
                    HasSubstr("UB in UF"), HasSubstr("UF in UB")));
}

TEST(FaceletFault, FirstFaultWins) {
  // Lower case and a wrong centre: the character is checked first.
  std::string s = kSolved;
  s[2] = 'u';
  s[22] = 'U';
  fault_message(s, CubeFault::BadCharacter);
}

TEST(FaceletCube, ValidatingAGoodStringDoesNotAllocate) {
  const std::string s = to_facelets(random_cube(std::uint64_t{5}));
  const std::size_t before = test::allocation_count();
  const CubieCube c = parse_facelets(s);
  const FaceletCube f(c);
  EXPECT_EQ(test::allocation_count(), before);
  EXPECT_EQ(f.str(), s);
  // The counter does see allocations: a 54-character std::string needs one.
  EXPECT_EQ(to_facelets(c), s);
  EXPECT_GT(test::allocation_count(), before);
}

TEST(FaceletCube, ToFaceletsRejectsOutOfRangeCubies) {
  CubieCube c;
  c.cp[3] = 9;
  EXPECT_THROW(to_facelets(c), std::invalid_argument);
}

TEST(FaceletCube, SuperflipIsValidWithAllEdgesFlipped) {
  CubieCube c;
  apply_moves(c, parse_moves("U R2 F B R B2 R U2 L B2 R U' D' R2 F R' L B2 U2 F2"));
  CubieCube expected;
  expected.eo.fill(1);
  EXPECT_EQ(c, expected);
  EXPECT_EQ(parse_facelets(to_facelets(expected)), expected);
}

// Real cubes read by a robot's camera: github.com/dwalton76/rubiks-color-resolver
// (tests/test-data, MIT licence), copied to tests/data/cube-colours/ (see its README.md).
std::vector<std::pair<std::string, std::string>> expected_cubes() {
  std::ifstream in(std::string(BIMANIP_TEST_DATA_DIR) + "/cube-colours/expected.tsv");
  std::vector<std::pair<std::string, std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string file, facelets;
    fields >> file >> facelets;
    rows.emplace_back(file, facelets);
  }
  return rows;
}

TEST(FaceletCube, RealCubesFromColourResolverParse) {
  const auto rows = expected_cubes();
  ASSERT_EQ(rows.size(), 4u) << "tests/data/cube-colours/expected.tsv missing or changed";
  for (const auto& [file, facelets] : rows) {
    EXPECT_NO_THROW(parse_facelets(facelets)) << file;
    EXPECT_EQ(to_facelets(parse_facelets(facelets)), facelets) << file;
  }
}

TEST(FaceletCube, CheckerboardIsM2E2S2) {
  std::string checkerboard;
  for (const auto& [file, facelets] : expected_cubes())
    if (file == "3x3x3-checkerboard.txt") checkerboard = facelets;
  ASSERT_FALSE(checkerboard.empty());
  FaceletCube c;
  apply_moves(c, parse_moves("M2 E2 S2"));
  EXPECT_EQ(c.str(), checkerboard);
}

}  // namespace
}  // namespace bimanip::cube
