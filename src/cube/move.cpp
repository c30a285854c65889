#include "bimanip/cube/move.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace bimanip::cube {
namespace {

// ---- geometry: every sticker as a point and an outward normal on the cube [-1, 1]^3 ----
// x points to R, y to U, z to F; each face is laid out as in the usual net.

struct Vec {
  int v[3];
};
struct Sticker {
  Vec pos;
  Vec normal;
};

constexpr Sticker sticker_at(int index) {
  const int f = index / 9, r = index % 9 / 3, c = index % 3;
  switch (static_cast<Face>(f)) {
    case Face::U:
      return {{c - 1, 1, r - 1}, {0, 1, 0}};
    case Face::R:
      return {{1, 1 - r, 1 - c}, {1, 0, 0}};
    case Face::F:
      return {{c - 1, 1 - r, 1}, {0, 0, 1}};
    case Face::D:
      return {{c - 1, -1, 1 - r}, {0, -1, 0}};
    case Face::L:
      return {{-1, 1 - r, c - 1}, {-1, 0, 0}};
    case Face::B:
      return {{1 - c, 1 - r, -1}, {0, 0, -1}};
  }
  return {};
}

// The inverse of sticker_at.
constexpr int index_of(const Sticker& s) {
  const auto [x, y, z] = s.pos.v;
  const auto rc = [](Face f, int r, int c) { return static_cast<int>(f) * 9 + r * 3 + c; };
  if (s.normal.v[1] == 1) return rc(Face::U, z + 1, x + 1);
  if (s.normal.v[0] == 1) return rc(Face::R, 1 - y, 1 - z);
  if (s.normal.v[2] == 1) return rc(Face::F, 1 - y, x + 1);
  if (s.normal.v[1] == -1) return rc(Face::D, 1 - z, x + 1);
  if (s.normal.v[0] == -1) return rc(Face::L, 1 - y, z + 1);
  return rc(Face::B, 1 - y, 1 - x);
}

// A quarter turn clockwise as seen from the +axis side.
constexpr Vec rotate(Vec p, int axis) {
  const auto [x, y, z] = p.v;
  switch (axis) {
    case 0:
      return {{x, z, -y}};
    case 1:
      return {{-z, y, x}};
    default:
      return {{y, -x, z}};
  }
}

// Which layers a move turns, about which axis, and in which sense.
struct TurnGeometry {
  int axis;        // 0 x, 1 y, 2 z
  bool clockwise;  // clockwise seen from +axis (else from -axis)
  int layers;      // bit k set: the layer at coordinate k - 1 turns
};

constexpr int kNeg = 1, kMid = 2, kPos = 4;
constexpr std::array<TurnGeometry, kMoveKinds> kGeometry{{
    {1, true, kPos},
    {0, true, kPos},
    {2, true, kPos},  // U R F
    {1, false, kNeg},
    {0, false, kNeg},
    {2, false, kNeg},  // D L B
    {1, true, kPos | kMid},
    {0, true, kPos | kMid},
    {2, true, kPos | kMid},  // Uw Rw Fw
    {1, false, kNeg | kMid},
    {0, false, kNeg | kMid},
    {2, false, kNeg | kMid},  // Dw Lw Bw
    {0, false, kMid},
    {1, false, kMid},
    {2, true, kMid},  // M E S
    {0, true, 7},
    {1, true, 7},
    {2, true, 7},  // x y z
}};

using Permutation = std::array<std::uint8_t, kFacelets>;

constexpr Permutation quarter_turn(const TurnGeometry& g) {
  Permutation to{};
  for (int i = 0; i < kFacelets; ++i) {
    Sticker s = sticker_at(i);
    if (g.layers & (1 << (s.pos.v[g.axis] + 1))) {
      for (int k = 0; k < (g.clockwise ? 1 : 3); ++k) {
        s.pos = rotate(s.pos, g.axis);
        s.normal = rotate(s.normal, g.axis);
      }
    }
    to[i] = static_cast<std::uint8_t>(index_of(s));
  }
  return to;
}

// kTurns[kind][q - 1]: where each sticker goes after q quarter turns.
constexpr std::array<std::array<Permutation, 3>, kMoveKinds> kTurns = [] {
  std::array<std::array<Permutation, 3>, kMoveKinds> t{};
  for (int m = 0; m < kMoveKinds; ++m) {
    t[m][0] = quarter_turn(kGeometry[m]);
    for (int q = 1; q < 3; ++q)
      for (int i = 0; i < kFacelets; ++i) t[m][q][i] = t[m][0][t[m][q - 1][i]];
  }
  return t;
}();

// ---- notation ----

constexpr std::array<std::string_view, kMoveKinds> kNames{
    "U", "R", "F", "D", "L", "B", "Uw", "Rw", "Fw", "Dw", "Lw", "Bw", "M", "E", "S", "x", "y", "z"};

constexpr std::string_view kFaceLetters = "URFDLB";
constexpr std::string_view kWideLetters = "urfdlb";

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool starts_move(char c) {
  return kFaceLetters.find(c) != std::string_view::npos ||
         kWideLetters.find(c) != std::string_view::npos ||
         std::string_view("MESxyzXYZ").find(c) != std::string_view::npos;
}
constexpr std::string_view kCurlyPrime = "\xE2\x80\x99";  // ’, as pasted from web pages

class MoveParser {
 public:
  explicit MoveParser(std::string_view text) : text_(text) {}

  std::vector<Move> parse() {
    std::vector<Move> out;
    struct Group {
      std::size_t start;      // first move of the group in `out`
      int token;              // token index of its '('
      std::size_t character;  // and where it is in the text
    };
    std::vector<Group> groups;
    while (skip_space()) {
      ++token_;
      token_start_ = pos_;
      const char c = text_[pos_];
      if (c == '(') {
        ++pos_;
        groups.push_back({out.size(), token_, token_start_});
      } else if (c == ')') {
        ++pos_;
        if (groups.empty()) fail("unmatched", ": no '(' before it");
        const std::size_t start = groups.back().start;
        groups.pop_back();
        close_group(out, start);
      } else if (starts_move(c)) {
        out.push_back(move());
        if (out.size() > kMaxParsedMoves) fail_too_long();
      } else {
        while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '(' &&
               text_[pos_] != ')')
          ++pos_;
        fail("unknown move", ": moves are U R F D L B, Uw/u ..., M E S, x y z");
      }
    }
    if (!groups.empty()) {
      token_ = groups.back().token;
      token_start_ = groups.back().character;
      pos_ = token_start_ + 1;
      fail("unclosed", ": no ')' after it");
    }
    return out;
  }

 private:
  bool skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
    return pos_ < text_.size();
  }

  std::string_view current() const { return text_.substr(token_start_, pos_ - token_start_); }

  // "<what> '<token>' at token 3 (character 5)<hint>"
  [[noreturn]] void fail(std::string_view what, std::string_view hint = "") const {
    throw std::invalid_argument(std::string(what) + " '" + std::string(current()) + "' at token " +
                                std::to_string(token_) + " (character " +
                                std::to_string(token_start_ + 1) + ")" + std::string(hint));
  }
  [[noreturn]] void fail_too_long() const {
    fail("sequence grows past " + std::to_string(kMaxParsedMoves) + " moves with");
  }

  // Reads a suffix of primes and one run of digits ("2", "'", "2'", "'2", "12"): returns
  // (the number, 0 if none, -1 if malformed: a leading zero or digits split by a prime;
  // the callers reject it) and the number of primes.
  std::pair<int, int> suffix() {
    int number = 0, digits = 0, primes = 0;
    bool malformed = false;
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (is_digit(c)) {
        malformed |= (digits == 0 && c == '0') || (digits > 0 && !is_digit(text_[pos_ - 1]));
        number = std::min(number * 10 + (c - '0'), 1000000);
        ++digits;
        ++pos_;
      } else if (c == '\'') {
        ++primes;
        ++pos_;
      } else if (text_.substr(pos_, kCurlyPrime.size()) == kCurlyPrime) {
        ++primes;
        pos_ += kCurlyPrime.size();
      } else {
        break;
      }
    }
    return {malformed ? -1 : number, primes};
  }

  Move move() {
    const char c = text_[pos_++];
    MoveKind kind{};
    if (auto f = kFaceLetters.find(c); f != std::string_view::npos) {
      const bool wide = pos_ < text_.size() && text_[pos_] == 'w';
      pos_ += wide ? 1 : 0;
      kind = static_cast<MoveKind>(f + (wide ? 6 : 0));
    } else if (auto w = kWideLetters.find(c); w != std::string_view::npos) {
      kind = static_cast<MoveKind>(w + 6);
    } else {
      // "MES" then "xyz" and its upper-case spelling "XYZ".
      const auto i = static_cast<int>(std::string_view("MESxyzXYZ").find(c));
      kind = static_cast<MoveKind>(static_cast<int>(MoveKind::M) + (i < 3 ? i : 3 + (i - 3) % 3));
    }
    const auto [number, primes] = suffix();
    if ((number != 0 && number != 2) || primes > 1) {
      const std::string name(kNames[static_cast<std::size_t>(kind)]);
      fail("bad turn amount in", ": write " + name + ", " + name + "2 or " + name + "'");
    }
    int q = number == 2 ? 2 : 1;
    if (primes == 1) q = (4 - q) % 4;
    return {kind, static_cast<std::uint8_t>(q)};
  }

  // ')' then an optional repeat count and prime: (A)3 repeats A, (A)' inverts it.
  void close_group(std::vector<Move>& out, std::size_t start) {
    const auto [number, primes] = suffix();
    if (number < 0 || primes > 1) fail("bad repeat count in", ": write (...)N or (...)'");
    if (primes == 1) {
      std::reverse(out.begin() + static_cast<std::ptrdiff_t>(start), out.end());
      for (auto it = out.begin() + static_cast<std::ptrdiff_t>(start); it != out.end(); ++it)
        it->quarter_turns = static_cast<std::uint8_t>(4 - it->quarter_turns);
    }
    const std::size_t len = out.size() - start;
    const std::size_t repeat = number == 0 ? 1 : static_cast<std::size_t>(number);
    if (len > 0 && repeat > kMaxParsedMoves / len) fail_too_long();
    if (out.size() + len * (repeat - 1) > kMaxParsedMoves) fail_too_long();
    for (std::size_t r = 1; r < repeat; ++r)
      for (std::size_t i = 0; i < len; ++i) out.push_back(out[start + i]);
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t token_start_ = 0;
  int token_ = 0;
};

}  // namespace

std::vector<Move> parse_moves(std::string_view text) { return MoveParser(text).parse(); }

std::vector<FaceTurn> parse_face_turns(std::string_view text) {
  return to_face_turns(parse_moves(text));
}

std::string format_move(Move move) {
  const auto k = static_cast<std::size_t>(move.kind);
  if (k >= kNames.size() || move.quarter_turns < 1 || move.quarter_turns > 3)
    throw std::invalid_argument("format_move: not a move");
  return std::string(kNames[k]) + (move.quarter_turns == 2   ? "2"
                                   : move.quarter_turns == 3 ? "'"
                                                             : "");
}

std::string format_moves(std::span<const Move> moves) {
  std::string s;
  for (const Move& m : moves) (s.empty() ? s : s += ' ') += format_move(m);
  return s;
}

std::string format_moves(std::span<const FaceTurn> turns) {
  std::string s;
  for (const FaceTurn& t : turns) (s.empty() ? s : s += ' ') += format_move(to_move(t));
  return s;
}

std::vector<Move> inverse(std::span<const Move> moves) {
  std::vector<Move> inv(moves.rbegin(), moves.rend());
  for (Move& m : inv) m.quarter_turns = static_cast<std::uint8_t>(4 - m.quarter_turns);
  return inv;
}

std::vector<FaceTurn> inverse(std::span<const FaceTurn> turns) {
  std::vector<FaceTurn> inv(turns.rbegin(), turns.rend());
  for (FaceTurn& t : inv) t.quarter_turns = static_cast<std::uint8_t>(4 - t.quarter_turns);
  return inv;
}

namespace {
void require_face_turns(std::span<const Move> moves) {
  for (std::size_t i = 0; i < moves.size(); ++i)
    if (!is_face_turn(moves[i]))
      throw std::invalid_argument("move '" + format_move(moves[i]) + "' (move " +
                                  std::to_string(i + 1) +
                                  ") turns a middle layer or the whole cube; a cubie state keeps "
                                  "its centres fixed, so only U R F D L B turns apply to it");
}
}  // namespace

std::vector<FaceTurn> to_face_turns(std::span<const Move> moves) {
  require_face_turns(moves);
  std::vector<FaceTurn> turns;
  turns.reserve(moves.size());
  for (const Move& m : moves) turns.push_back({static_cast<Face>(m.kind), m.quarter_turns});
  return turns;
}

void apply(FaceletCube& cube, const Move& move) {
  const auto k = static_cast<std::size_t>(move.kind);
  if (k >= kTurns.size() || move.quarter_turns < 1 || move.quarter_turns > 3)
    throw std::invalid_argument("apply: not a move");
  cube.permute(kTurns[k][move.quarter_turns - 1]);
}

void apply_moves(FaceletCube& cube, std::span<const Move> moves) {
  for (const Move& m : moves) apply(cube, m);
}

void apply_moves(CubieCube& cube, std::span<const Move> moves) {
  require_face_turns(moves);
  for (const Move& m : moves) apply_face_turn(cube, static_cast<Face>(m.kind), m.quarter_turns);
}

void apply_moves(CubieCube& cube, std::span<const FaceTurn> turns) {
  for (const FaceTurn& t : turns) apply(cube, t);
}

}  // namespace bimanip::cube
