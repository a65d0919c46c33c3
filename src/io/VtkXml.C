#include "VtkXml.H"

#include "AtomicFile.H"

#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace seep {

namespace {

constexpr std::size_t blockBytes = 32768; // VTK's block size
constexpr int offsetWidth = 20;           // digits reserved for an offset attribute

// One array compressed: the header [blocks, block size, size of the last partial block (0:
// none), compressed size of each block] as UInt64, then the zlib blocks. The header is written
// first with zeros and patched once the blocks' sizes are known.
void writeCompressed(AtomicFile& out, const VtkXmlArray& a)
{
    const std::size_t bytes = a.tuples * a.bytesPerTuple;
    const std::size_t blocks = (bytes + blockBytes - 1) / blockBytes;
    std::vector<std::uint64_t> header(3 + blocks, 0);
    header[0] = blocks;
    header[1] = blockBytes;
    header[2] = bytes % blockBytes;
    const long headerAt = out.position();
    out.write(header.data(), header.size() * sizeof(std::uint64_t));

    // tuples straddle blocks (24-byte vectors do not divide 32 KiB): fill, cut whole blocks off
    // the front, carry the rest over
    std::vector<unsigned char> raw(blockBytes + 64 * a.bytesPerTuple), packed(compressBound(blockBytes));
    std::size_t filled = 0, next = 0, block = 0;
    const auto emit = [&](std::size_t blockSize) {
        uLongf packedBytes = static_cast<uLongf>(packed.size());
        // level 1: a fifth of level 6's time for 3 % more bytes (332 018 particles of the matched
        // dam break: 0.12 s and 4.89 MB against 0.68 s and 4.73 MB)
        if (compress2(packed.data(), &packedBytes, raw.data(), static_cast<uLong>(blockSize), 1) != Z_OK)
            throw std::runtime_error("zlib could not compress '" + a.name + "'");
        out.write(packed.data(), packedBytes);
        header[3 + block++] = packedBytes;
        std::memmove(raw.data(), raw.data() + blockSize, filled - blockSize);
        filled -= blockSize;
    };
    while (next < a.tuples)
    {
        const std::size_t count = std::min((raw.size() - filled) / a.bytesPerTuple, a.tuples - next);
        a.fill(next, count, raw.data() + filled);
        filled += count * a.bytesPerTuple;
        next += count;
        while (filled >= blockBytes) emit(blockBytes);
    }
    if (filled > 0) emit(filled);
    out.overwrite(headerAt, std::string_view(reinterpret_cast<const char*>(header.data()),
                                             header.size() * sizeof(std::uint64_t)));
}

// The value of attribute `name` inside the element text `element` (between '<' and '>').
std::string attributeIn(const std::string& element, const std::string& name)
{
    const std::string key = " " + name + "=\"";
    const std::size_t at = element.find(key);
    if (at == std::string::npos) return "";
    const std::size_t end = element.find('"', at + key.size());
    return end == std::string::npos ? "" : element.substr(at + key.size(), end - at - key.size());
}

std::uint64_t readUInt64(const std::string& data, std::size_t at, const std::filesystem::path& file)
{
    if (at + 8 > data.size()) throw std::runtime_error(file.string() + ": appended data ends early (damaged file)");
    std::uint64_t v;
    std::memcpy(&v, data.data() + at, 8);
    return v;
}

} // namespace

void VtkXmlText::array(VtkXmlArray a, const std::string& indent, const std::string& attributes)
{
    xml_ += indent + "<DataArray type=\"" + a.type + "\" Name=\"" + xmlEscape(a.name) + "\"";
    if (a.components > 1) xml_ += " NumberOfComponents=\"" + std::to_string(a.components) + "\"";
    if (!attributes.empty()) xml_ += " " + attributes;
    xml_ += " format=\"appended\" offset=\"";
    arrays_.emplace_back(std::move(a), xml_.size());
    xml_ += std::string(offsetWidth, ' ') + "\"/>\n";
}

void VtkXmlText::write(const std::filesystem::path& file) const
{
    AtomicFile out(file);
    out.write(xml_);
    out.write("  <AppendedData encoding=\"raw\">\n   _");
    const long base = out.position();
    for (const auto& [array, placeholder] : arrays_)
    {
        out.overwrite(long(placeholder), std::to_string(out.position() - base));
        writeCompressed(out, array);
    }
    out.write("\n  </AppendedData>\n</VTKFile>\n");
    out.commit();
}

std::string VtkXmlContent::attribute(const std::string& element, const std::string& name) const
{
    const std::size_t at = xml.find("<" + element + " ");
    if (at == std::string::npos) return "";
    return attributeIn(xml.substr(at, xml.find('>', at) - at), name);
}

VtkXmlContent readVtkXml(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open " + file.string());
    std::ostringstream ss;
    ss << in.rdbuf();
    const std::string data = ss.str();
    const auto fail = [&](const std::string& what) -> std::runtime_error {
        return std::runtime_error(file.string() + ": " + what);
    };

    VtkXmlContent c;
    const std::size_t appended = data.find("<AppendedData");
    if (appended == std::string::npos) throw fail("no appended data (not a VTK XML file written by seepSph)");
    c.xml = data.substr(0, appended);
    if (c.attribute("VTKFile", "header_type") != "UInt64" || c.attribute("VTKFile", "byte_order") != "LittleEndian" ||
        c.attribute("VTKFile", "compressor") != "vtkZLibDataCompressor")
        throw fail("not in the form seepSph writes (UInt64 headers, little endian, zlib blocks)");
    const std::size_t tagEnd = data.find('>', appended);
    if (tagEnd == std::string::npos || attributeIn(data.substr(appended, tagEnd - appended), "encoding") != "raw")
        throw fail("appended data not raw (base64: written by VTK's default writer, not seepSph)");
    const std::size_t underscore = data.find('_', tagEnd);
    if (underscore == std::string::npos) throw fail("appended data without its '_' marker");
    const std::size_t base = underscore + 1;

    for (std::size_t at = c.xml.find("<DataArray"); at != std::string::npos; at = c.xml.find("<DataArray", at + 1))
    {
        const std::string element = c.xml.substr(at, c.xml.find('>', at) - at);
        const std::string name = attributeIn(element, "Name"), type = attributeIn(element, "type");
        if (attributeIn(element, "format") != "appended") throw fail("array '" + name + "' is not appended");
        if (type != "Float64" && type != "Int64" && type != "UInt8")
            throw fail("array '" + name + "' has type " + type);
        const std::size_t width = type == "UInt8" ? 1 : 8;
        const std::string comps = attributeIn(element, "NumberOfComponents");
        std::string offsetText = attributeIn(element, "offset"); // padded with spaces (by VTK too)
        offsetText.erase(offsetText.find_last_not_of(' ') + 1);
        offsetText.erase(0, offsetText.find_first_not_of(' '));
        std::size_t offset = 0;
        int components = 1;
        const auto [end, ec] = std::from_chars(offsetText.data(), offsetText.data() + offsetText.size(), offset);
        if (ec != std::errc() || end != offsetText.data() + offsetText.size())
            throw fail("array '" + name + "' has no valid offset");
        if (!comps.empty() &&
            (std::from_chars(comps.data(), comps.data() + comps.size(), components).ec != std::errc() ||
             components < 1))
            throw fail("array '" + name + "' has a bad NumberOfComponents");

        std::size_t p = base + offset;
        const std::uint64_t blocks = readUInt64(data, p, file), block = readUInt64(data, p + 8, file),
                            last = readUInt64(data, p + 16, file);
        if (blocks > data.size() || block == 0 || block > (std::uint64_t(1) << 30))
            throw fail("array '" + name + "' has a damaged header");
        p += 24;
        std::vector<std::uint64_t> sizes(blocks);
        for (auto& s : sizes)
        {
            s = readUInt64(data, p, file);
            p += 8;
        }
        std::vector<unsigned char> raw;
        for (std::uint64_t b = 0; b < blocks; ++b)
        {
            const std::uint64_t want = b + 1 == blocks && last > 0 ? last : block;
            if (p + sizes[b] > data.size()) throw fail("array '" + name + "' ends early (damaged file)");
            const std::size_t at0 = raw.size();
            raw.resize(at0 + want);
            uLongf got = static_cast<uLongf>(want);
            if (uncompress(raw.data() + at0, &got, reinterpret_cast<const Bytef*>(data.data() + p),
                           static_cast<uLong>(sizes[b])) != Z_OK ||
                got != want)
                throw fail("array '" + name + "': a zlib block does not decompress (damaged file)");
            p += sizes[b];
        }
        if (raw.size() % width != 0) throw fail("array '" + name + "' is not a whole number of values");
        std::vector<double>& values = c.arrays[name];
        values.resize(raw.size() / width);
        for (std::size_t k = 0; k < values.size(); ++k)
        {
            if (type == "Float64")
                std::memcpy(&values[k], raw.data() + 8 * k, 8);
            else if (type == "UInt8")
                values[k] = double(raw[k]);
            else
            {
                std::int64_t v;
                std::memcpy(&v, raw.data() + 8 * k, 8);
                values[k] = double(v);
            }
        }
        c.components[name] = components;
    }
    return c;
}

std::string exactNumber(double v)
{
    char buf[64];
    return std::string(buf, std::to_chars(buf, buf + sizeof(buf), v).ptr);
}

std::string xmlEscape(const std::string& s)
{
    std::string out;
    for (char ch : s)
    {
        switch (ch)
        {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&apos;";
            break;
        default:
            out += ch;
        }
    }
    return out;
}

} // namespace seep
