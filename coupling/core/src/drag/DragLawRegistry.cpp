// The one table of drag laws: name -> creator. Add a law here.
#include "bedflow/coupling/drag/DragLaw.hpp"
#include "bedflow/coupling/drag/DenseLaws.hpp"
#include "bedflow/coupling/drag/SingleSphereLaws.hpp"

namespace bedflow::coupling {

const DragLawRegistry& DragLawRegistry::builtIn()
{
    static const DragLawRegistry registry = [] {
        DragLawRegistry r;
        r.add("SchillerNaumann", [] { return std::make_unique<SchillerNaumannDrag>(); });
        r.add("Ergun",           [] { return std::make_unique<ErgunDrag>(); });
        r.add("WenYu",           [] { return std::make_unique<WenYuDrag>(); });
        r.add("Gidaspow",        [] { return std::make_unique<GidaspowDrag>(); });
        r.add("GidaspowBlended", [] { return std::make_unique<GidaspowBlendedDrag>(); });
        r.add("DiFelice",        [] { return std::make_unique<DiFeliceDrag>(); });
        r.add("KochHill",        [] { return std::make_unique<KochHillDrag>(); });
        r.add("Beetstra",        [] { return std::make_unique<BeetstraDrag>(); });
        return r;
    }();
    return registry;
}

}  // namespace bedflow::coupling
