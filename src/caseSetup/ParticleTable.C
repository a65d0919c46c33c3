#include "ParticleTable.H"

#include "Dictionary.H"

#include <iomanip>
#include <sstream>

namespace seep {

namespace fs = std::filesystem;

ParticleColumns columnsOf(const ParticleTable& t)
{
    ParticleColumns c;
    c.size = t.size();
    c.position = [&t](std::size_t i) { return t.positions[i]; };
    c.U = [&t](std::size_t i) { return t.U[i]; };
    c.p = [&t](std::size_t i) { return t.p[i]; };
    c.rho = [&t](std::size_t i) { return t.rho[i]; };
    c.mass = [&t](std::size_t i) { return t.mass[i]; };
    c.porosity = [&t](std::size_t i) { return t.porosity[i]; };
    c.type = [&t](std::size_t i) { return t.type[i]; };
    c.id = [&t](std::size_t i) { return t.id[i]; };
    c.zone = [&t](std::size_t i) { return t.zone[i]; };
    c.zoneNames = t.zoneNames;
    return c;
}

void writeParticleFields(const fs::path& dir, const std::string& timeName, const ParticleColumns& c, int precision)
{
    fs::create_directories(dir);
    writeVectorField(dir / "positions", timeName, c.size, c.position, precision);
    writeVectorField(dir / "U", timeName, c.size, c.U, precision);
    writeScalarField(dir / "p", timeName, c.size, c.p, precision);
    writeScalarField(dir / "rho", timeName, c.size, c.rho, precision);
    writeScalarField(dir / "mass", timeName, c.size, c.mass, precision);
    writeScalarField(dir / "porosity", timeName, c.size, c.porosity, precision);
    writeLabelField(dir / "type", timeName, c.size, c.type);
    writeLabelField(dir / "id", timeName, c.size, c.id);
    writeLabelField(dir / "zone", timeName, c.size, c.zone);
    if (c.U0)
    {
        writeVectorField(dir / "U_0", timeName, c.size, c.U0, precision);
        writeScalarField(dir / "rho_0", timeName, c.size, c.rho0, precision);
        writeScalarField(dir / "drhodtDiffusion_0", timeName, c.size, c.diffusion0, precision);
    }
    std::ostringstream z;
    z << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
      << "    location    \"" << timeName << "\";\n    object      soilZones;\n}\n"
      << "// names of the soil zones that the `zone` field indexes (from constant/porousProperties)\n"
      << "zones (";
    for (const auto& n : c.zoneNames) z << ' ' << n;
    z << " );\n";
    writeFileAtomically(dir / "soilZones", z.str());
}

void writeParticleTable(const fs::path& dir, const std::string& timeName, const ParticleTable& t, int precision)
{
    writeParticleFields(dir, timeName, columnsOf(t), precision);
}

ParticleTable readParticleTable(const fs::path& dir)
{
    ParticleTable t;
    t.positions = readVectorField(dir / "positions");
    t.U = readVectorField(dir / "U");
    t.p = readScalarField(dir / "p");
    t.rho = readScalarField(dir / "rho");
    t.mass = readScalarField(dir / "mass");
    t.porosity = readScalarField(dir / "porosity");
    t.type = readLabelField(dir / "type");
    t.id = readLabelField(dir / "id");
    t.zone = readLabelField(dir / "zone");
    const bool old[] = {fs::exists(dir / "U_0"), fs::exists(dir / "rho_0"), fs::exists(dir / "drhodtDiffusion_0")};
    if (old[0] || old[1] || old[2])
    {
        for (const auto& [present, name] : {std::pair{old[0], "U_0"}, {old[1], "rho_0"}, {old[2], "drhodtDiffusion_0"}})
            if (!present)
                throw InputError((dir / name).string(), 0,
                                 "missing: the old-time fields U_0, rho_0 and drhodtDiffusion_0 go together "
                                 "(delete all three to start the Verlet scheme afresh)");
        t.U0 = readVectorField(dir / "U_0");
        t.rho0 = readScalarField(dir / "rho_0");
        t.diffusion0 = readScalarField(dir / "drhodtDiffusion_0");
    }
    const std::size_t n = t.positions.size();
    const std::pair<const char*, std::size_t> sizes[] = {
        {"U", t.U.size()},
        {"p", t.p.size()},
        {"rho", t.rho.size()},
        {"mass", t.mass.size()},
        {"porosity", t.porosity.size()},
        {"type", t.type.size()},
        {"id", t.id.size()},
        {"zone", t.zone.size()},
        {"U_0", t.U0.empty() ? n : t.U0.size()},
        {"rho_0", t.rho0.empty() ? n : t.rho0.size()},
        {"drhodtDiffusion_0", t.diffusion0.empty() ? n : t.diffusion0.size()}};
    for (const auto& [name, size] : sizes)
        if (size != n)
            throw InputError((dir / name).string(), 0,
                             "holds " + std::to_string(size) + " values but positions holds " + std::to_string(n));
    const Dictionary zones = Dictionary::readFile(dir / "soilZones");
    for (const Token& tok : zones.entry("zones").tokens)
        if (tok.type == Token::Type::word) t.zoneNames.push_back(tok.text);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (t.type[i] < 0 || t.type[i] > 4)
            throw InputError((dir / "type").string(), 0,
                             "particle " + std::to_string(i) + " has unknown type " + std::to_string(t.type[i]) +
                                 " (0..4)");
        if (t.type[i] == 2 && (t.zone[i] < 0 || t.zone[i] >= long(t.zoneNames.size())))
            throw InputError((dir / "zone").string(), 0,
                             "soil particle " + std::to_string(i) + " names zone " + std::to_string(t.zone[i]) +
                                 ", not one of soilZones");
    }
    return t;
}

void writeSolverState(const fs::path& dir, const std::string& timeName, const SolverState& s)
{
    fs::create_directories(dir);
    std::ostringstream o;
    o << std::setprecision(17);
    o << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
      << "    location    \"" << timeName << "/uniform\";\n    object      solverState;\n}\n"
      << "time            " << s.time << ";\n"
      << "step            " << s.step << ";\n"
      << "deltaT          " << s.deltaT << ";\n"
      << "nextId          " << s.nextId << ";\n"
      << "volumeIn        " << s.counters.volumeIn << ";\n"
      << "volumeOut       " << s.counters.volumeOut << ";\n"
      << "emitted         " << s.counters.emitted << ";\n"
      << "removed         " << s.counters.removed << ";\n"
      << "lost            " << s.counters.lost << ";\n"
      << "intoWalls       " << s.counters.intoWalls << ";\n"
      << "keptOutOfWalls  " << s.counters.keptOutOfWalls << ";\n";
    if (s.counters.drained > 0) o << "drained         " << s.counters.drained << ";\n";
    if (s.counters.keptOffPiles > 0) o << "keptOffPiles    " << s.counters.keptOffPiles << ";\n";
    writeFileAtomically(dir / "solverState", o.str());
}

SolverState readSolverState(const fs::path& dir)
{
    SolverState s;
    const fs::path file = dir / "solverState";
    if (!fs::exists(file)) return s;
    const Dictionary d = Dictionary::readFile(file);
    s.time = d.getOrDefault<double>("time", -1.0);
    s.step = d.get<long>("step");
    s.deltaT = d.get<double>("deltaT");
    s.nextId = d.get<long>("nextId");
    s.counters.volumeIn = d.get<double>("volumeIn");
    s.counters.volumeOut = d.get<double>("volumeOut");
    s.counters.emitted = d.get<long>("emitted");
    s.counters.removed = d.get<long>("removed");
    s.counters.lost = d.get<long>("lost");
    s.counters.intoWalls = d.get<long>("intoWalls");
    s.counters.keptOutOfWalls = d.getOrDefault<long>("keptOutOfWalls", 0);
    s.counters.drained = d.getOrDefault<long>("drained", 0);
    s.counters.keptOffPiles = d.getOrDefault<long>("keptOffPiles", 0);
    return s;
}

} // namespace seep
