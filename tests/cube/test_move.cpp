#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "bimanip/cube/move.hpp"

namespace bimanip::cube {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

FaceletCube after(std::string_view moves) {
  FaceletCube c;
  apply_moves(c, parse_moves(moves));
  return c;
}

// `n` random moves drawn from the first `kinds` move kinds.
std::vector<Move> random_moves(std::mt19937& rng, int n, int kinds) {
  std::vector<Move> moves;
  for (int i = 0; i < n; ++i)
    moves.push_back({static_cast<MoveKind>(static_cast<int>(rng() % static_cast<unsigned>(kinds))),
                     static_cast<std::uint8_t>(1 + rng() % 3)});
  return moves;
}

std::string parse_error(std::string_view moves) {
  try {
    parse_moves(moves);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted " << moves;
  return {};
}

TEST(Move, ParsesWhatCubersType) {
  EXPECT_EQ(parse_moves("R U2 F'"),
            (std::vector<Move>{{MoveKind::R, 1}, {MoveKind::U, 2}, {MoveKind::F, 3}}));
  EXPECT_EQ(parse_moves("R2'"), parse_moves("R2"));
  EXPECT_EQ(parse_moves("R'2"), parse_moves("R2"));
  EXPECT_EQ(parse_moves("R\xE2\x80\x99"), parse_moves("R'"));  // typographic prime
  EXPECT_EQ(parse_moves("Rw u' Lw2"),
            (std::vector<Move>{{MoveKind::Rw, 1}, {MoveKind::Uw, 3}, {MoveKind::Lw, 2}}));
  EXPECT_EQ(parse_moves("r"), parse_moves("Rw"));
  EXPECT_EQ(parse_moves("M E' S2 x y' z2"), (std::vector<Move>{{MoveKind::M, 1},
                                                               {MoveKind::E, 3},
                                                               {MoveKind::S, 2},
                                                               {MoveKind::X, 1},
                                                               {MoveKind::Y, 3},
                                                               {MoveKind::Z, 2}}));
  EXPECT_EQ(parse_moves("X"), parse_moves("x"));
  EXPECT_EQ(parse_moves("RUR'U'"), parse_moves("R U R' U'"));
  EXPECT_EQ(parse_moves("  R\tU\n"), parse_moves("R U"));
  EXPECT_TRUE(parse_moves("").empty());
  EXPECT_TRUE(parse_moves("   ").empty());
}

TEST(Move, ExpandsGroups) {
  EXPECT_EQ(parse_moves("(R U R' U')3").size(), 12u);
  EXPECT_EQ(parse_moves("(R U)2"), parse_moves("R U R U"));
  EXPECT_EQ(parse_moves("(R U2)'"), parse_moves("U2 R'"));
  EXPECT_EQ(parse_moves("((R) U)2 F"), parse_moves("R U R U F"));
}

TEST(Move, ErrorsNameTokenAndIndex) {
  EXPECT_THAT(parse_error("R U Q"),
              AllOf(HasSubstr("unknown move 'Q'"), HasSubstr("token 3"), HasSubstr("character 5")));
  EXPECT_THAT(parse_error("R 7"), HasSubstr("unknown move '7' at token 2"));
  EXPECT_THAT(parse_error("R3"),
              AllOf(HasSubstr("bad turn amount in 'R3' at token 1"), HasSubstr("R, R2 or R'")));
  EXPECT_THAT(parse_error("U R''"), HasSubstr("'R''' at token 2"));
  EXPECT_THAT(parse_error("R02"), HasSubstr("bad turn amount in 'R02'"));
  EXPECT_THAT(parse_error("(R)05"), HasSubstr("bad repeat count"));
  EXPECT_THAT(parse_error("R2'2"), HasSubstr("bad turn amount"));
  EXPECT_THAT(parse_error("(R)2'2"), HasSubstr("bad repeat count"));
  EXPECT_THAT(parse_error("R U)"), HasSubstr("unmatched ')' at token 3"));
  EXPECT_THAT(parse_error("F (R U"), HasSubstr("unclosed '(' at token 2 (character 3)"));
  EXPECT_THAT(parse_error("(R)0"), HasSubstr("bad repeat count"));
  EXPECT_THAT(parse_error("((((R U)99)99)99)99"), HasSubstr("sequence grows past"));
}

TEST(Move, FormatsAndRoundTrips) {
  EXPECT_EQ(format_moves(parse_moves("R U2 F' Rw M2 x' E S' y z2")), "R U2 F' Rw M2 x' E S' y z2");
  EXPECT_EQ(format_moves(parse_moves("r u'")), "Rw Uw'");
  const std::vector<FaceTurn> turns{{Face::R, 1}, {Face::U, 2}, {Face::F, 3}};
  EXPECT_EQ(format_moves(turns), "R U2 F'");
  EXPECT_EQ(parse_face_turns("R U2 F'"), turns);
  EXPECT_EQ(format_moves(inverse(turns)), "F U2 R'");
  CubieCube c;
  apply_moves(c, turns);
  EXPECT_FALSE(c.is_solved());
  apply_moves(c, inverse(turns));
  EXPECT_TRUE(c.is_solved());
  EXPECT_EQ(format_moves(std::vector<Move>{}), "");
}

TEST(Move, EveryMoveHasOrderFour) {
  for (int k = 0; k < kMoveKinds; ++k) {
    const Move m{static_cast<MoveKind>(k), 1};
    FaceletCube c;
    for (int q = 1; q <= 4; ++q) {
      apply(c, m);
      EXPECT_EQ(c == FaceletCube(), q == 4) << format_move(m) << " x" << q;
    }
  }
}

TEST(Move, SexyMoveHasOrderSix) {
  EXPECT_EQ(after("(R U R' U')6"), FaceletCube());
  EXPECT_NE(after("(R U R' U')3"), FaceletCube());
}

TEST(Move, SlicesWideMovesAndRotationsAgree) {
  EXPECT_EQ(after("M"), after("R L' x'"));
  EXPECT_EQ(after("E"), after("U D' y'"));
  EXPECT_EQ(after("S"), after("F' B z"));
  EXPECT_EQ(after("r"), after("R M'"));
  EXPECT_EQ(after("Lw"), after("L M"));
  EXPECT_EQ(after("Uw"), after("U E'"));
  EXPECT_EQ(after("d"), after("D E"));
  EXPECT_EQ(after("f"), after("F S"));
  EXPECT_EQ(after("b"), after("B S'"));
  EXPECT_EQ(after("x"), after("R M' L'"));
  EXPECT_EQ(after("y"), after("U E' D'"));
  EXPECT_EQ(after("z"), after("F S B'"));
}

TEST(Move, FaceTurnsMatchTheCubieTables) {
  // The sticker permutations come from geometry; Kociemba's cubie tables must agree.
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const auto moves = random_moves(rng, 20, 6);
    FaceletCube f;
    apply_moves(f, moves);
    CubieCube c;
    apply_moves(c, moves);
    EXPECT_EQ(f.str(), FaceletCube(c).str()) << format_moves(moves);
  }
}

TEST(Move, SequenceThenInverseIsIdentity) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const auto moves = random_moves(rng, 30, kMoveKinds);
    FaceletCube c;
    apply_moves(c, moves);
    EXPECT_EQ(FaceletCube::parse(c.str()), c);  // every sticker state reached is a valid cube
    apply_moves(c, inverse(moves));
    EXPECT_EQ(c, FaceletCube()) << format_moves(moves);
    EXPECT_EQ(parse_moves(format_moves(moves)), moves);
  }
}

TEST(Move, CubieCubeTakesOnlyFaceTurns) {
  CubieCube c;
  try {
    apply_moves(c, parse_moves("R U M2 F"));
    FAIL() << "accepted a slice";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("'M2'"), HasSubstr("move 3")));
  }
  EXPECT_TRUE(c.is_solved());  // unchanged
  EXPECT_THROW(parse_face_turns("x"), std::invalid_argument);
}

}  // namespace
}  // namespace bimanip::cube
