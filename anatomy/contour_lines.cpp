#include "anatomy/contour_lines.hpp"

#include <array>
#include <unordered_map>

namespace stylet {
namespace {

// Edges are numbered by their first corner: 2 k for the one to the right of corner k, 2 k + 1 for the one
// above it (k = j * columns + i).
struct Segment {
  long from_edge, to_edge;
};

}  // namespace

std::vector<std::vector<Eigen::Vector2d>> contourLines(const GridSamples& grid, double level) {
  const int nu = grid.columns, nv = grid.rows;
  std::vector<std::vector<Eigen::Vector2d>> lines;
  if (nu < 2 || nv < 2 || grid.values.size() != static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv))
    return lines;
  const auto value = [&](int i, int j) { return grid.values[static_cast<std::size_t>(j) * nu + i]; };
  const auto edgeOf = [nu](int i, int j, bool up) {
    return 2L * (static_cast<long>(j) * nu + i) + (up ? 1 : 0);
  };
  const auto crossing = [&](long edge) {
    const long corner = edge / 2;
    const int i = static_cast<int>(corner % nu), j = static_cast<int>(corner / nu);
    const bool up = edge % 2 == 1;
    const double a = value(i, j), b = up ? value(i, j + 1) : value(i + 1, j);
    const double t = (level - a) / (b - a);
    return up ? Eigen::Vector2d(i, j + t) : Eigen::Vector2d(i + t, j);
  };
  std::vector<Segment> segments;
  for (int j = 0; j + 1 < nv; ++j) {
    for (int i = 0; i + 1 < nu; ++i) {
      // Corners counter-clockwise from (i, j); bit set where the value is below the level.
      const double c[4] = {value(i, j), value(i + 1, j), value(i + 1, j + 1), value(i, j + 1)};
      int below = 0;
      for (int k = 0; k < 4; ++k)
        if (c[k] < level) below |= 1 << k;
      if (below == 0 || below == 15) continue;
      // The cell's edges counter-clockwise: bottom (0-1), right (1-2), top (3-2), left (0-3).
      const std::array<long, 4> edge = {edgeOf(i, j, false), edgeOf(i + 1, j, true), edgeOf(i, j + 1, false),
                                        edgeOf(i, j, true)};
      const auto crosses = [&](int e) {
        const int a = e, b = (e + 1) % 4;
        return ((below >> a) & 1) != ((below >> b) & 1);
      };
      std::array<int, 4> crossed{};
      int count = 0;
      for (int e = 0; e < 4; ++e)
        if (crosses(e)) crossed[count++] = e;
      if (count == 2) {
        segments.push_back({edge[crossed[0]], edge[crossed[1]]});
      } else {  // a saddle: corners 0 and 2 on one side, 1 and 3 on the other
        const bool centre_below = 0.25 * (c[0] + c[1] + c[2] + c[3]) < level;
        const bool corner0_below = (below & 1) != 0;
        if (centre_below == corner0_below) {  // corner 0's side joins corner 2's: cut off corners 1 and 3
          segments.push_back({edge[0], edge[1]});
          segments.push_back({edge[2], edge[3]});
        } else {  // cut off corners 0 and 2
          segments.push_back({edge[3], edge[0]});
          segments.push_back({edge[1], edge[2]});
        }
      }
    }
  }
  // Chain the segments through the edges they share (each edge crossing belongs to at most two cells).
  std::unordered_map<long, std::array<int, 2>> at_edge;
  at_edge.reserve(segments.size() * 2);
  for (int s = 0; s < static_cast<int>(segments.size()); ++s)
    for (const long e : {segments[s].from_edge, segments[s].to_edge}) {
      auto [it, added] = at_edge.try_emplace(e, std::array<int, 2>{s, -1});
      if (!added) it->second[1] = s;
    }
  std::vector<bool> used(segments.size(), false);
  const auto other = [&](long e, int s) {
    const auto& pair = at_edge.at(e);
    return pair[0] == s ? pair[1] : pair[0];
  };
  const auto walk = [&](int s, long e, std::vector<long>& edges) {  // from segment s through its end e
    while (true) {
      edges.push_back(e);
      const int next = other(e, s);
      if (next < 0 || used[next]) return;
      used[next] = true;
      e = segments[next].from_edge == e ? segments[next].to_edge : segments[next].from_edge;
      s = next;
    }
  };
  for (int s = 0; s < static_cast<int>(segments.size()); ++s) {
    if (used[s]) continue;
    used[s] = true;
    std::vector<long> forward, backward;
    walk(s, segments[s].to_edge, forward);
    const bool closed = forward.size() > 1 && forward.back() == segments[s].from_edge;
    if (!closed) walk(s, segments[s].from_edge, backward);
    std::vector<Eigen::Vector2d> line;
    for (auto it = backward.rbegin(); it != backward.rend(); ++it) line.push_back(crossing(*it));
    if (closed) line.push_back(crossing(segments[s].from_edge));
    for (const long e : forward) line.push_back(crossing(e));
    lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace stylet
