// fix ID GROUP bedflow/staticbed file FILE [max_contacts N] model ... (as pair_style gran)
//
// A restrained bed that is not made of atoms: the spheres of FILE (a
// LIGGGHTS data file, atom_style granular: "id type diameter density x y z"
// in its Atoms section, as packedbed.py bed writes it) held once, each rank
// keeping those within reach of its subdomain in a uniform cell grid. The
// atoms of GROUP meet them through the contact model given after `model`,
// which must be the pair style's combination (checked) with the same
// settings: it is evaluated exactly as pair_style gran evaluates a pair
// whose partner is frozen (bedflow/frozen), so a particle moves as it does
// against today's frozen atoms: partner at rest, m* = the particle's mass,
// contact history per particle and bead. The beads are never integrated,
// binned by the neighbour lists, exchanged, or seen by walls.
//
// Contact history follows LIGGGHTS 3.8's pair: created at first touch,
// advanced while the two overlap, kept unchanged when the contact ends, and
// carried over a neighbour build only when the two overlap at that build
// (so a contact that ends and starts again before the next build resumes
// its old tangential spring, as with frozen atoms). It moves with its atom
// and is written to restart files; the bed file's bead count and checksum
// are too, and a resumed run refuses a changed file. At most N (default 8)
// beads per particle hold history; a stale one (not touching) makes room
// for a new contact, and a particle touching more than N at once stops the
// run with a message.
//
// Output: compute_vector 1 = beads in the file, 2 = beads held summed over
// ranks (each rank holds its share plus the reach), 3 = particle-bead
// contacts at the last force evaluation (summed over ranks).
#ifndef BEDFLOW_FIX_STATIC_BED_H
#define BEDFLOW_FIX_STATIC_BED_H

#include "fix.h"

#include "bed/sphere_grid.h"
#include "bed/static_obstacle.h"
#include "contact/static_partner_contact.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace LAMMPS_NS
{
class FixPropertyAtom;
}

namespace bedflow
{

class FixStaticBed : public LAMMPS_NS::Fix, public StaticObstacle
{
public:
    FixStaticBed(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
    ~FixStaticBed() override;

    int setmask() override;
    void post_create() override;
    void init() override;
    void setup_pre_force(int) override;
    void pre_force(int) override;
    void setup(int) override;
    void post_force(int) override;
    double compute_vector(int i) override;
    void write_restart(FILE* fp) override;
    void restart(char* buf) override;
    //- The beads' types, for LIGGGHTS' check that the used types are 1..n
    int min_type() override { return minType_; }
    int max_type() override { return maxType_; }
    bool overlaps(const double x[3], double radius) const override;
    std::map<int, double> typeDiameters() const override { return typeDiameters_; }

private:
    //- Rank 0 reads the file, every rank gets all beads (then keeps its share).
    std::vector<StaticSphere> readBed();
    //- Keeps the beads within reach of this rank's subdomain, in the grid.
    void holdLocalShare();
    //- Per local particle: the beads within radius sum + skin (the pair's
    //  neighbour criterion); drops the history of beads no longer listed.
    void buildCandidates();
    //- The history slot of bead `id` of particle i (a new one on first touch).
    double* historySlot(int i, long beadId);

    std::string file_;
    int maxContacts_ = 8;
    std::unique_ptr<StaticPartnerContact> contact_;
    std::int64_t hash_ = 0;
    int slotSize_ = 1;  //- bead id + the contact's history doubles

    long beadsInFile_ = 0;
    double checksum_ = 0.0;
    double maxBeadRadius_ = 0.0;
    int minType_ = 0, maxType_ = 0;
    std::map<int, double> typeDiameters_;
    double reach_ = 0.0;         //- the share's halo around the subdomain [m]
    double heldFor_[6] = {0, 0, 0, 0, 0, 0};  //- subdomain the share was taken for
    bool held_ = false;
    SphereGrid<StaticSphere> grid_;
    std::unordered_map<long, int> localIndex_;  //- bead id -> index in grid_.spheres()

    std::vector<int> candidateStart_;
    std::vector<int> candidates_;
    int builtFor_ = -1;  //- nlocal at the last candidate build

    std::string historyId_;
    LAMMPS_NS::FixPropertyAtom* history_ = nullptr;

    long contactsNow_ = 0;
    bool restartChecked_ = false;
    long restartBeads_ = -1;
    double restartChecksum_ = 0.0;
};

}  // namespace bedflow

#endif
