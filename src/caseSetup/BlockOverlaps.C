#include "BlockOverlaps.H"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>
#include <utility>

namespace seep {

namespace {

// Water in soil is the mixture; a wall in soil (a cut-off wall, a sheet pile) is where the water
// cannot be, whatever soil particles lie under it.
bool mayOverlap(const BlockRows& a, const BlockRows& b)
{
    return (a.material == BlockMaterial::soil) != (b.material == BlockMaterial::soil);
}

struct Overlap
{
    long particles = 0;
    double x = 0.0, y = 0.0; // a particle of the later block that overlaps
};

} // namespace

void checkBlockOverlaps(const ParticleTable& table, const std::vector<BlockRows>& blocks, double dp)
{
    const double reach = 0.75 * dp;
    // particles sorted by their cell of side dp: the neighbours within reach are in the 3 x 3 cells around
    const auto cellOf = [&](std::size_t i) {
        return std::pair<std::int64_t, std::int64_t>(std::llround(std::floor(table.positions[i][0] / dp)),
                                                     std::llround(std::floor(table.positions[i][1] / dp)));
    };
    std::vector<std::pair<std::pair<std::int64_t, std::int64_t>, std::uint32_t>> sorted;
    std::vector<std::uint16_t> blockOf(table.size());
    for (std::size_t b = 0; b < blocks.size(); ++b)
        for (std::size_t i = blocks[b].first; i < blocks[b].end; ++i)
        {
            blockOf[i] = std::uint16_t(b);
            sorted.emplace_back(cellOf(i), std::uint32_t(i));
        }
    std::sort(sorted.begin(), sorted.end());

    std::map<std::pair<std::size_t, std::size_t>, Overlap> overlaps; // (earlier, later) block
    std::vector<std::size_t> hit;                                    // the earlier blocks that particle i overlaps
    for (const auto& [cell, i] : sorted)
    {
        hit.clear();
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dy = -1; dy <= 1; ++dy)
            {
                const std::pair<std::int64_t, std::int64_t> near{cell.first + dx, cell.second + dy};
                auto j = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(near, std::uint32_t(0)));
                for (; j != sorted.end() && j->first == near; ++j)
                {
                    const std::size_t bi = blockOf[i], bj = blockOf[j->second];
                    if (bj >= bi || mayOverlap(blocks[bi], blocks[bj])) continue;
                    if (std::find(hit.begin(), hit.end(), bj) != hit.end()) continue;
                    const double ex = table.positions[i][0] - table.positions[j->second][0];
                    const double ey = table.positions[i][1] - table.positions[j->second][1];
                    if (ex * ex + ey * ey < reach * reach) hit.push_back(bj);
                }
            }
        for (std::size_t bj : hit)
        {
            Overlap& o = overlaps[{bj, blockOf[i]}];
            if (o.particles++ == 0) o.x = table.positions[i][0], o.y = table.positions[i][1];
        }
    }
    if (overlaps.empty()) return;
    // the first pair in file order
    const auto& [pair, o] = *overlaps.begin();
    const BlockRows& a = blocks[pair.first];
    const BlockRows& b = blocks[pair.second];
    std::ostringstream m;
    m << "blocks '" << a.name << "' (" << a.type << ", line " << a.where.line << ") and '" << b.name << "' (" << b.type
      << ") overlap: " << o.particles << " particle" << (o.particles > 1 ? "s" : "") << " of '" << b.name
      << "' lie closer than 0.75 dp to those of '" << a.name << "', one at (" << o.x << ' ' << o.y
      << "). Only soil may share its space (with water, its pores, or a wall); move or shrink one of the boxes";
    if (overlaps.size() > 1) m << " (" << overlaps.size() - 1 << " more overlapping pair(s) after this one)";
    throw InputError(b.where.file, b.where.line, m.str());
}

} // namespace seep
