// compile(): cull passes nothing depends on (Filament-style reference counting), check the order, and
// derive every barrier from the access table through per-resource sync tracking.
#include <vector>

#include "graph/graph_impl.h"

namespace tavs::graph {

namespace {

std::string hex(uint64_t v) {
    static const char* digits = "0123456789abcdef";
    std::string s;
    do {
        s.insert(s.begin(), digits[v & 0xf]);
        v >>= 4;
    } while (v);
    return "0x" + s;
}

// Reference counts over resource versions: a version is alive while a kept pass reads it or it is a
// root; a pass is kept while one of the versions it writes is alive (or it has side effects).
std::vector<bool> cull(const FrameGraph::Impl& g) {
    const size_t passCount = g.passes.size();
    std::vector<uint32_t> base(g.resources.size());
    uint32_t nodes = 0;
    for (size_t r = 0; r < g.resources.size(); ++r) {
        base[r] = nodes;
        nodes += g.resources[r].version() + 1;
    }
    auto node = [&](uint32_t resource, uint32_t version) { return base[resource] + version; };
    std::vector<uint32_t> nodeRefs(nodes, 0), nodeWriter(nodes, kNoPass), passRefs(passCount, 0);
    for (size_t r = 0; r < g.resources.size(); ++r)
        for (uint32_t v = 0; v <= g.resources[r].version(); ++v)
            nodeWriter[node(uint32_t(r), v)] = g.resources[r].writerOf[v];
    for (size_t p = 0; p < passCount; ++p)
        for (const ResourceUse& u : g.passes[p].uses) {
            if (u.dependsOnInput) ++nodeRefs[node(u.resource, u.inVersion)];
            if (u.writes) ++passRefs[p];
        }

    // Roots: what the frame hands on beyond itself.
    for (auto [resource, version] : g.outputs) ++nodeRefs[node(resource, version)];
    for (size_t r = 0; r < g.resources.size(); ++r) {
        const Resource& res = g.resources[r];
        const bool persistentWritten = res.kind == ResourceKind::Persistent && res.version() > 0;
        if (persistentWritten || res.hasFinal) ++nodeRefs[node(uint32_t(r), res.version())];
    }

    std::vector<bool> kept(passCount, true);
    std::vector<uint32_t> dead;  // versions nobody needs
    auto cullPass = [&](size_t p) {
        kept[p] = false;
        for (const ResourceUse& u : g.passes[p].uses)
            if (u.dependsOnInput && --nodeRefs[node(u.resource, u.inVersion)] == 0)
                dead.push_back(node(u.resource, u.inVersion));
    };
    for (size_t p = 0; p < passCount; ++p)
        if (passRefs[p] == 0 && !g.passes[p].sideEffect) cullPass(p);
    for (uint32_t n = 0; n < nodes; ++n)
        if (nodeRefs[n] == 0) dead.push_back(n);
    while (!dead.empty()) {
        uint32_t n = dead.back();
        dead.pop_back();
        uint32_t writer = nodeWriter[n];
        if (writer == kNoPass || !kept[writer]) continue;
        if (--passRefs[writer] == 0 && !g.passes[writer].sideEffect) cullPass(writer);
    }
    return kept;
}

ImageBarrier toImageBarrier(uint32_t id, const SyncBarrier& b) {
    return {id, b.srcStages, b.dstStages, b.srcAccess, b.dstAccess, b.oldLayout, b.newLayout};
}
BufferBarrier toBufferBarrier(uint32_t id, const SyncBarrier& b) {
    return {id, b.srcStages, b.dstStages, b.srcAccess, b.dstAccess};
}

}  // namespace

void FrameGraph::Impl::compile() {
    // Outputs must still be the latest version: a later write would hide what was marked.
    for (auto [resource, version] : outputs) {
        const Resource& r = resources[resource];
        if (version > r.version() || (version == 0 && r.kind == ResourceKind::Transient))
            throw GraphError("markOutput: " + describe(resource) + " version " + std::to_string(version) +
                             " was never written");
        if (version != r.version())
            throw GraphError("markOutput: " + describe(resource) + " version " + std::to_string(version) +
                             " was superseded by version " + std::to_string(r.version()) + " (written by pass '" +
                             passes[r.writerOf[r.version()]].name + "')");
    }

    // Checked for culled passes too, so that a pass which is rarely kept cannot hide without one.
    for (const Pass& pass : passes)
        if (pass.stage == kNoStage) throw GraphError("pass '" + pass.name + "' declares no stage");

    const std::vector<bool> kept = cull(*this);
    plan = CompiledPlan{};
    used.assign(resources.size(), false);
    imageUsage.assign(resources.size(), 0);
    bufferUsage.assign(resources.size(), 0);
    endState.clear();
    for (const Resource& r : resources) endState.push_back(r.initial);

    for (uint32_t p = 0; p < passes.size(); ++p) {
        const Pass& pass = passes[p];
        if (!kept[p]) {
            plan.culled.push_back(pass.name);
            continue;
        }
        CompiledPass cp{p, pass.name, pass.stage, {}, {}};
        for (const ResourceUse& u : pass.uses) {
            const Resource& r = resources[u.resource];
            // Declaration order is the execution order: a handle can only come from an earlier pass.
            const uint32_t producer = r.writerOf[u.inVersion];
            if (producer != kNoPass && producer >= p)
                throw GraphError("pass '" + pass.name + "': " + describe(u.resource) +
                                 " is produced by a later pass '" + passes[producer].name + "'");
            used[u.resource] = true;
            imageUsage[u.resource] |= u.imageUsage;
            bufferUsage[u.resource] |= u.bufferUsage;
            if (r.kind != ResourceKind::Transient) {
                // Persistent and imported resources were created with fixed usage (0 = not stated).
                const uint64_t have = r.isImage
                                          ? (r.kind == ResourceKind::Persistent ? r.persistentImage->physical().usage
                                                                                : r.importedImage.usage)
                                          : (r.kind == ResourceKind::Persistent ? r.persistentBuffer->physical().usage
                                                                                : r.importedBuffer.usage);
                const uint64_t need = r.isImage ? u.imageUsage : u.bufferUsage;
                if (have != 0 && (need & ~have) != 0)
                    throw GraphError("pass '" + pass.name + "': " + describe(u.resource) + " lacks usage " +
                                     hex(need & ~have) + " needed for " + accessName(u.firstAccess));
            }
            SyncUse use{u.stages, u.access, u.layout, u.writes, r.isImage};
            if (auto b = applyUse(endState[u.resource], use)) {
                if (r.isImage)
                    cp.imageBarriers.push_back(toImageBarrier(u.resource, *b));
                else
                    cp.bufferBarriers.push_back(toBufferBarrier(u.resource, *b));
            }
        }
        plan.passes.push_back(std::move(cp));
    }

    for (uint32_t id = 0; id < resources.size(); ++id) {
        const Resource& r = resources[id];
        if (!r.hasFinal) continue;
        SyncUse use{r.final.stages, r.final.access, r.final.layout, (r.final.access & kWriteAccessMask) != 0,
                    r.isImage};
        if (auto b = applyUse(endState[id], use)) {
            if (r.isImage)
                plan.finalImageBarriers.push_back(toImageBarrier(id, *b));
            else
                plan.finalBufferBarriers.push_back(toBufferBarrier(id, *b));
        }
    }
    compiled = true;
}

}  // namespace tavs::graph
