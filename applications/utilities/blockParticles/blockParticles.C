// blockParticles: fills the geometry blocks of system/blockParticlesDict with particles and
// writes them as the initial time directory 0/ (positions, U, p, rho, mass, porosity, type, id,
// zone). Like blockMesh: run it once before the solver, again after changing dp or the blocks.
#include "Arguments.H"
#include "CaseSettings.H"
#include "Dictionary.H"
#include "ParticleBlocks.H"
#include "ParticleTable.H"

#include <iostream>
#include <map>

using namespace seep;

int main(int argc, char** argv)
{
    return runApplicationMain(
        argc, argv, "blockParticles",
        "Builds the particles of the geometry blocks in system/blockParticlesDict\n"
        "and writes them to the time directory 0/.",
        [](const Arguments& args) {
            const auto& dir = args.caseDir;
            // everything is read and generated before anything is written
            const CaseSettings settings = readCaseSettings(dir);
            const Dictionary blocks = Dictionary::readFile(dir / "system/blockParticlesDict");
            const ParticleTable table = generateParticles(blocks, settings, dir);

            writeParticleTable(dir / "0", "0", table, 17);

            std::map<long, long> count;
            for (long t : table.type) ++count[t];
            std::cout << "Particles written to " << (dir / "0").string()
                      << " with dp = " << readParticleBlocks(blocks, settings).dp << " m:\n";
            for (int t = 0; t < kindCount; ++t) std::cout << "    " << kindNames[t] << ' ' << count[t] << '\n';
            std::cout << "    total " << table.size() << "\n\nEnd\n";
            return 0;
        },
        "Nothing was written.");
}
