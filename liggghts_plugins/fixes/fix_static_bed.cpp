#include "fixes/fix_static_bed.h"

#include "common/argument_reader.h"
#include "common/restart_state.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_property_atom.h"
#include "force.h"
#include "granular_pair_style.h"
#include "modify.h"
#include "neighbor.h"
#include "pair_gran.h"
#include "update.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

namespace bedflow
{

using namespace LAMMPS_NS;

namespace
{
const char* const styleName = "fix bedflow/staticbed";

//- FNV-1a over the bytes of a value, folded into a double-exact integer
std::uint64_t fold(std::uint64_t h, const void* data, std::size_t n)
{
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ p[k]) * 1099511628211ULL;
    return h;
}
}  // namespace

FixStaticBed::FixStaticBed(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg), historyId_(std::string(id) + "_history")
{
    // the fix's own keywords, then from 'model' on the contact model as
    // pair_style gran takes it
    int modelAt = narg;
    for (int k = 3; k < narg; ++k)
        if (std::strcmp(arg[k], "model") == 0)
        {
            modelAt = k;
            break;
        }
    ArgumentReader args(lmp, styleName, id, modelAt, arg, 3);
    while (!args.done())
    {
        const std::string key = args.keyword();
        if (key == "file")
            file_ = args.word(key);
        else if (key == "max_contacts")
            maxContacts_ = static_cast<int>(args.integerAtLeast(key, 1));
        else
            args.unknown(key, "file, max_contacts, model (then the contact model as pair_style gran takes it)");
    }
    if (file_.empty()) args.failMessage("keyword 'file' is required: the data file of the bed's spheres");
    if (modelAt == narg)
        args.failMessage("keyword 'model' is required, followed by the pair style's contact model and "
                         "settings (e.g. 'model voigt tangential history')");
    if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
        args.failMessage("needs atom_style granular (radius, mass, omega and torque per atom)");

    int n = narg - modelAt;
    char** a = &arg[modelAt];
    hash_ = LIGGGHTS::PairStyles::Factory::instance().selectVariant("gran", n, a, force->custom_contact_models);
    contact_.reset(hash_ > 0 ? createStaticPartnerContact(lmp, hash_) : nullptr);
    if (!contact_)
        args.failMessage("the contact model after 'model' is not one registered for static partners "
                         "(those of liggghts_plugins/registration/style_table.cpp, e.g. 'model voigt "
                         "tangential history'); it must be the pair style's");
    contact_->settings(n, a);
    slotSize_ = 1 + contact_->historySize();

    // beads read once here (restart() compares a resumed run's record with them)
    const std::vector<StaticSphere> all = readBed();
    beadsInFile_ = static_cast<long>(all.size());
    for (const StaticSphere& s : all)
    {
        maxBeadRadius_ = std::max(maxBeadRadius_, s.radius);
        minType_ = minType_ == 0 ? s.type : std::min(minType_, s.type);
        maxType_ = std::max(maxType_, s.type);
        const auto it = typeDiameters_.find(s.type);
        typeDiameters_[s.type] = it == typeDiameters_.end() ? 2.0 * s.radius : std::min(it->second, 2.0 * s.radius);
    }

    vector_flag = 1;
    size_vector = 3;
    global_freq = 1;
    extvector = 0;
    restart_global = 1;
}

FixStaticBed::~FixStaticBed() = default;

std::vector<StaticSphere> FixStaticBed::readBed()
{
    std::vector<double> flat;
    std::string problem;
    double sum = 0.0;
    if (comm->me == 0)
    {
        std::ifstream in(file_);
        std::ostringstream why;
        if (!in)
            why << "cannot open file '" << file_ << "'";
        std::string line;
        long expected = -1, lineNo = 0;
        bool inAtoms = false;
        std::vector<long> ids;
        std::uint64_t h = 1469598103934665603ULL;
        while (why.str().empty() && std::getline(in, line))
        {
            ++lineNo;
            const std::string text = line.substr(0, line.find('#'));
            std::istringstream words(text);
            std::vector<std::string> w;
            for (std::string s; words >> s;) w.push_back(s);
            if (w.empty()) continue;
            if (!inAtoms)
            {
                if (w.size() >= 2 && w[1] == "atoms") expected = std::atol(w[0].c_str());
                if (w[0] == "Atoms") inAtoms = true;
                continue;
            }
            if (static_cast<long>(ids.size()) == expected) break;
            double v[7];
            char* end = nullptr;
            bool ok = w.size() >= 7;
            for (int k = 0; ok && k < 7; ++k)
            {
                v[k] = std::strtod(w[k].c_str(), &end);
                ok = *end == '\0' && std::isfinite(v[k]);
            }
            const int type = ok ? static_cast<int>(v[1]) : 0;
            if (!ok)
                why << "line " << lineNo << " '" << line << "': expected 'id type diameter density x y z' (numbers)";
            else if (v[0] < 1 || v[0] != std::floor(v[0]))
                why << "line " << lineNo << ": id " << w[0] << " is not a positive integer";
            else if (type < 1 || type > atom->ntypes || v[1] != type)
                why << "line " << lineNo << ": type " << w[1] << " is not an atom type 1.." << atom->ntypes;
            else if (!(v[2] > 0.0))
                why << "line " << lineNo << ": diameter " << w[2] << " is not > 0";
            else
            {
                for (int d = 0; d < 3; ++d)
                    if (v[4 + d] < domain->boxlo[d] || v[4 + d] > domain->boxhi[d])
                    {
                        why << "line " << lineNo << ": bead " << w[0] << " at " << w[4] << " " << w[5] << " " << w[6]
                            << " lies outside the simulation box (" << "xyz"[d] << " " << domain->boxlo[d] << " to "
                            << domain->boxhi[d] << ")";
                        break;
                    }
            }
            if (!why.str().empty()) break;
            ids.push_back(static_cast<long>(v[0]));
            const double bead[6] = {v[4], v[5], v[6], 0.5 * v[2], v[1], v[0]};
            flat.insert(flat.end(), bead, bead + 6);
            h = fold(h, bead, sizeof bead);
        }
        if (why.str().empty())
        {
            if (!inAtoms || expected < 0)
                why << "no 'N atoms' header line or no Atoms section";
            else if (static_cast<long>(ids.size()) != expected)
                why << "the header declares " << expected << " atoms, the Atoms section holds " << ids.size();
            else
            {
                std::sort(ids.begin(), ids.end());
                const auto dup = std::adjacent_find(ids.begin(), ids.end());
                if (dup != ids.end()) why << "bead id " << *dup << " appears twice";
            }
        }
        problem = why.str();
        sum = static_cast<double>(h >> 11);  // 53 bits: exact in a double
    }
    int length = static_cast<int>(problem.size());
    MPI_Bcast(&length, 1, MPI_INT, 0, world);
    if (length > 0)
    {
        const std::string msg = std::string(styleName) + " (id " + id + "): bed file '" + file_ + "': " + problem;
        error->one(FLERR, msg.c_str());
    }
    long count = static_cast<long>(flat.size() / 6);
    MPI_Bcast(&count, 1, MPI_LONG, 0, world);
    MPI_Bcast(&sum, 1, MPI_DOUBLE, 0, world);
    flat.resize(static_cast<std::size_t>(count) * 6);
    if (count > 0) MPI_Bcast(flat.data(), static_cast<int>(flat.size()), MPI_DOUBLE, 0, world);
    checksum_ = sum;
    std::vector<StaticSphere> beads(static_cast<std::size_t>(count));
    for (long k = 0; k < count; ++k)
    {
        StaticSphere& s = beads[static_cast<std::size_t>(k)];
        const double* b = &flat[static_cast<std::size_t>(k) * 6];
        s.x[0] = b[0];
        s.x[1] = b[1];
        s.x[2] = b[2];
        s.radius = b[3];
        s.type = static_cast<int>(b[4]);
        s.id = static_cast<long>(b[5]);
    }
    return beads;
}

int FixStaticBed::setmask()
{
    return FixConst::PRE_FORCE | FixConst::POST_FORCE;
}

void FixStaticBed::post_create()
{
    // per particle: max_contacts slots of (bead id, the contact's history),
    // moved with the particle and written to restart files
    std::vector<std::string> words = {historyId_, "all", "property/atom", historyId_, "vector", "yes", "no", "no"};
    for (int k = 0; k < maxContacts_ * slotSize_; ++k) words.push_back("0");
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(&w[0]);
    history_ = modify->add_fix_property_atom(static_cast<int>(argv.size()), argv.data(), style);
}

void FixStaticBed::init()
{
    auto* pair = force->pair_match("gran", 0) ? static_cast<PairGran*>(force->pair) : nullptr;
    if (!pair)
    {
        const std::string msg = std::string(styleName) + " (id " + id + "): needs pair_style gran (its contact "
                                "properties and the particles' own contacts)";
        error->all(FLERR, msg.c_str());
    }
    if (pair->hashcode() != hash_)
    {
        const std::string msg = std::string(styleName) + " (id " + id + "): its contact model differs from the "
                                "pair style's; give after 'model' the pair_style gran model and settings";
        error->all(FLERR, msg.c_str());
    }
    contact_->init();
    // (held from here on: bedflow/inject may place particles before the first step)
    holdLocalShare();
    history_ = static_cast<FixPropertyAtom*>(modify->find_fix_property(historyId_.c_str(), "property/atom", "vector",
                                                                      maxContacts_ * slotSize_, 0, style));
}

void FixStaticBed::holdLocalShare()
{
    // reach: a particle listed at a neighbour build lies inside the
    // subdomain, and lists the beads within its radius + a bead's + skin
    double rParticle = 0.0, rAll = 0.0;
    for (int i = 0; i < atom->nlocal; ++i)
        if (atom->mask[i] & groupbit) rParticle = std::max(rParticle, atom->radius[i]);
    MPI_Allreduce(&rParticle, &rAll, 1, MPI_DOUBLE, MPI_MAX, world);
    const double wanted = std::max(rAll, maxBeadRadius_) + maxBeadRadius_ + neighbor->skin;
    bool same = held_ && wanted <= reach_;
    for (int d = 0; d < 3; ++d)
        same = same && heldFor_[d] == domain->sublo[d] && heldFor_[3 + d] == domain->subhi[d];
    int all = same ? 1 : 0, allSame = 0;
    MPI_Allreduce(&all, &allSame, 1, MPI_INT, MPI_MIN, world);
    if (allSame) return;
    reach_ = std::max(wanted, reach_);
    std::vector<StaticSphere> share;
    for (const StaticSphere& s : readBed())
    {
        bool inside = true;
        for (int d = 0; d < 3 && inside; ++d)
            inside = s.x[d] >= domain->sublo[d] - reach_ && s.x[d] <= domain->subhi[d] + reach_;
        if (inside) share.push_back(s);
    }
    grid_ = SphereGrid<StaticSphere>(std::move(share), 2.0 * std::max(maxBeadRadius_, 1e-300));
    localIndex_.clear();
    for (std::size_t k = 0; k < grid_.spheres().size(); ++k) localIndex_[grid_.spheres()[k].id] = static_cast<int>(k);
    for (int d = 0; d < 3; ++d)
    {
        heldFor_[d] = domain->sublo[d];
        heldFor_[3 + d] = domain->subhi[d];
    }
    held_ = true;
}

void FixStaticBed::buildCandidates()
{
    const int nlocal = atom->nlocal;
    const double skin = neighbor->skin;
    const double factor = neighbor->contactDistanceFactor;
    const std::vector<StaticSphere>& beads = grid_.spheres();
    candidateStart_.assign(static_cast<std::size_t>(nlocal) + 1, 0);
    candidates_.clear();
    double** hist = history_->array_atom;
    for (int i = 0; i < nlocal; ++i)
    {
        candidateStart_[static_cast<std::size_t>(i)] = static_cast<int>(candidates_.size());
        if (!(atom->mask[i] & groupbit)) continue;
        const double* x = atom->x[i];
        const double ri = atom->radius[i];
        grid_.near(x, (ri + maxBeadRadius_) * factor + skin, [&](std::size_t k) {
            const StaticSphere& s = beads[k];
            const double dx = x[0] - s.x[0], dy = x[1] - s.x[1], dz = x[2] - s.x[2];
            const double cut = (ri + s.radius) * factor + skin;
            if (dx * dx + dy * dy + dz * dz <= cut * cut) candidates_.push_back(static_cast<int>(k));
        });
        // at a neighbour build the pair carries a contact's history over
        // only when the two overlap then (LIGGGHTS 3.8, neigh_gran.cpp);
        // between builds a contact that ended keeps its history
        for (int m = 0; m < maxContacts_; ++m)
        {
            double* slot = &hist[i][m * slotSize_];
            if (slot[0] == 0.0) continue;
            const auto it = localIndex_.find(static_cast<long>(slot[0]));
            bool overlapping = false;
            if (it != localIndex_.end())
            {
                const StaticSphere& s = beads[static_cast<std::size_t>(it->second)];
                const double dx = x[0] - s.x[0], dy = x[1] - s.x[1], dz = x[2] - s.x[2];
                const double rs = (ri + s.radius) * factor;
                overlapping = dx * dx + dy * dy + dz * dz < rs * rs;
            }
            if (!overlapping) std::fill(slot, slot + slotSize_, 0.0);
        }
    }
    candidateStart_[static_cast<std::size_t>(nlocal)] = static_cast<int>(candidates_.size());
    builtFor_ = nlocal;
}

void FixStaticBed::setup_pre_force(int)
{
    holdLocalShare();
    buildCandidates();
}

void FixStaticBed::pre_force(int)
{
    // particles arrive, leave and migrate at neighbour builds only (the
    // share's check is collective: every rank builds then)
    if (neighbor->ago == 0)
    {
        holdLocalShare();
        buildCandidates();
    }
    else if (atom->nlocal != builtFor_)
        buildCandidates();
}

void FixStaticBed::setup(int vflag)
{
    post_force(vflag);
}

double* FixStaticBed::historySlot(int i, long beadId)
{
    double* h = history_->array_atom[i];
    int empty = -1;
    for (int m = 0; m < maxContacts_ && empty < 0; ++m)
        if (h[m * slotSize_] == 0.0) empty = m;
    if (empty < 0)
    {
        // full: the first bead not touched now makes room
        const double* x = atom->x[i];
        for (int m = 0; m < maxContacts_ && empty < 0; ++m)
        {
            const auto it = localIndex_.find(static_cast<long>(h[m * slotSize_]));
            bool touching = false;
            if (it != localIndex_.end())
            {
                const StaticSphere& t = grid_.spheres()[static_cast<std::size_t>(it->second)];
                const double dx = x[0] - t.x[0], dy = x[1] - t.x[1], dz = x[2] - t.x[2];
                const double rt = atom->radius[i] + t.radius;
                touching = dx * dx + dy * dy + dz * dz < rt * rt;
            }
            if (!touching) empty = m;
        }
        if (empty < 0)
        {
            std::ostringstream msg;
            msg << styleName << " (id " << id << "): particle " << atom->tag[i] << " touches more than "
                << maxContacts_ << " beads at once (max_contacts " << maxContacts_ << "); raise max_contacts";
            error->one(FLERR, msg.str().c_str());
        }
    }
    double* slot = &h[empty * slotSize_];
    std::fill(slot, slot + slotSize_, 0.0);
    slot[0] = static_cast<double>(beadId);
    return slot + 1;
}

void FixStaticBed::post_force(int)
{
    const int nlocal = std::min(atom->nlocal, builtFor_);
    const bool updateHistory = !update->setupflag;
    const std::vector<StaticSphere>& beads = grid_.spheres();
    double** f = atom->f;
    double** torque = atom->torque;
    contactsNow_ = 0;
    for (int i = 0; i < nlocal; ++i)
    {
        if (!(atom->mask[i] & groupbit)) continue;
        const int first = candidateStart_[static_cast<std::size_t>(i)];
        const int last = candidateStart_[static_cast<std::size_t>(i) + 1];
        for (int c = first; c < last; ++c)
        {
            const StaticSphere& s = beads[static_cast<std::size_t>(candidates_[static_cast<std::size_t>(c)])];
            const double* x = atom->x[i];
            const double dx = x[0] - s.x[0], dy = x[1] - s.x[1], dz = x[2] - s.x[2];
            const double rs = atom->radius[i] + s.radius;
            if (!(dx * dx + dy * dy + dz * dz < rs * rs)) continue;
            double* slot = nullptr;
            {
                double* h = history_->array_atom[i];
                for (int m = 0; m < maxContacts_ && !slot; ++m)
                    if (h[m * slotSize_] == static_cast<double>(s.id)) slot = &h[m * slotSize_] + 1;
            }
            if (!slot) slot = historySlot(i, s.id);
            if (contact_->addContact(i, s, slot, updateHistory, f[i], torque[i])) ++contactsNow_;
        }
    }
}

bool FixStaticBed::overlaps(const double x[3], double radius) const
{
    bool hit = false;
    const std::vector<StaticSphere>& beads = grid_.spheres();
    grid_.near(x, radius + maxBeadRadius_, [&](std::size_t k) {
        const StaticSphere& s = beads[k];
        const double dx = x[0] - s.x[0], dy = x[1] - s.x[1], dz = x[2] - s.x[2];
        const double r = radius + s.radius;
        hit = hit || dx * dx + dy * dy + dz * dz < r * r;
    });
    return hit;
}

double FixStaticBed::compute_vector(int i)
{
    if (i == 0) return static_cast<double>(beadsInFile_);
    double local = i == 1 ? static_cast<double>(grid_.spheres().size()) : static_cast<double>(contactsNow_);
    double total = 0.0;
    MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, world);
    return i <= 2 ? total : 0.0;
}

void FixStaticBed::write_restart(FILE* fp)
{
    if (comm->me != 0) return;
    writeRestartDoubles(fp, {static_cast<double>(beadsInFile_), checksum_});
}

void FixStaticBed::restart(char* buf)
{
    const double* list = reinterpret_cast<const double*>(buf);
    if (static_cast<long>(list[0]) != beadsInFile_ || list[1] != checksum_)
    {
        std::ostringstream msg;
        msg << styleName << " (id " << id << "): bed file '" << file_ << "' is not the one the restart was written "
            << "with (" << static_cast<long>(list[0]) << " beads then, " << beadsInFile_
            << " now, or their positions, sizes or types differ): resume with the bed it was written with";
        error->all(FLERR, msg.str().c_str());
    }
}

}  // namespace bedflow
