// The scene model tavs renders: triangle meshes placed by a node hierarchy, up to kMaxLights lights (any
// mix of spot, directional and point), one camera, a
// homogeneous participating medium, and animations that move some nodes. Loaded from glTF 2.0
// (gltf_loader.h) or built in code (tests, the host API). All quantities are in scene units.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace tavs::scene {

// glTF material alphaMode (spec 3.9.4): MASK discards fragments whose alpha is below the cutoff (in
// the surface and shadow-map passes); BLEND renders as OPAQUE (tavs does not blend surfaces).
enum class AlphaMode { Opaque, Mask, Blend };

// glTF sampler (spec 3.8.4 "Samplers"). Filters left undefined by the file are linear with linear
// mipmaps (trilinear); a minification filter without a mipmap mode samples the base level only.
enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };
enum class Filter { Nearest, Linear };
enum class MipFilter { None, Nearest, Linear };
struct Sampler {
    Filter mag = Filter::Linear;
    Filter min = Filter::Linear;
    MipFilter mip = MipFilter::Linear;
    Wrap wrapS = Wrap::Repeat;
    Wrap wrapT = Wrap::Repeat;
    friend bool operator==(const Sampler&, const Sampler&) = default;
};

// A decoded glTF image: 8-bit RGBA, row 0 is the top row (texture coordinate v = 0), colour
// sRGB-encoded as base-colour textures are (spec 3.9.2), alpha linear.
struct Image {
    std::string name;
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;  // width * height * 4
};

// A material's base-colour texture: which image, how it is sampled, which texture coordinate set
// it reads and the KHR_texture_transform that maps that set to image coordinates.
struct TextureRef {
    uint32_t image = 0;  // index into Scene::images
    Sampler sampler;
    uint32_t texCoord = 0;        // TEXCOORD_<texCoord> (0 or 1)
    glm::mat3 uvTransform{1.0f};  // uv' = (uvTransform * vec3(uv, 1)).xy (identity without the extension)
};

// One glTF mesh primitive (triangles only), in the local space of the node that references it.
struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;  // one per position; generated (area-weighted) when the file has none
    std::vector<uint32_t> indices;   // triangle list, 3 per triangle (non-indexed input gets 0..n-1)
    // Triangles-with-adjacency index list (6 per triangle, the GL_TRIANGLES_ADJACENCY layout:
    // v0, adj(v0v1), v1, adj(v1v2), v2, adj(v2v0)). A boundary edge (no neighbour) stores the
    // triangle's own opposite vertex, i.e. adj == the third vertex of the same triangle, which the
    // shadow-volume geometry shader detects and always extrudes. Built by buildAdjacency().
    std::vector<uint32_t> adjacency;
    bool closed = false;  // every edge has exactly two triangles (a closed 2-manifold)
    // Closed, and every connected piece encloses a positive volume: its triangles wind counter-clockwise seen
    // from outside, so seen from outside its bounds its back faces lie behind its front faces.
    bool outward = false;
    glm::vec4 baseColor{1.0f};
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};  // local-space AABB of positions
    // TEXCOORD_0 and TEXCOORD_1, one per position each (empty when the primitive has none).
    std::array<std::vector<glm::vec2>, 2> texcoords;
    std::optional<TextureRef> baseColorTexture;  // multiplies baseColor; its texCoord set is present
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;  // AlphaMode::Mask: fragments with alpha < alphaCutoff are discarded
};

struct Trs {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // (w, x, y, z)
    glm::vec3 scale{1.0f};
};

struct Node {
    std::string name;
    int parent = -1;  // index into Scene::nodes, -1 for a root
    std::vector<uint32_t> children;
    bool hasMatrix = false;  // glTF `matrix` given (then `trs` is ignored and not animatable)
    glm::mat4 matrix{1.0f};
    Trs trs;                       // rest pose
    std::vector<uint32_t> meshes;  // indices into Scene::meshes (one per primitive of its glTF mesh)
    bool animated = false;         // driven by an animation channel itself
    bool moving = false;           // animated itself or has an animated ancestor
};

enum class Interpolation { Step, Linear, CubicSpline };
enum class Path { Translation, Rotation, Scale };

struct Channel {
    uint32_t node = 0;
    Path path = Path::Translation;
    Interpolation interpolation = Interpolation::Linear;
    std::vector<float> times;       // strictly increasing, validated
    std::vector<glm::vec4> values;  // vec3 in xyz for T/S, quaternion (x,y,z,w) for R;
                                    // CUBICSPLINE: 3 per key (in-tangent, value, out-tangent)
};

struct Animation {
    std::string name;
    std::vector<Channel> channels;
    float duration = 0.0f;  // last key time over all channels
};

// A camera or light may be attached to a node: it then follows that node's world transform at every
// frame's time (Scene::cameraAt / lightAt), animated like any mesh. Without a node (-1) its world
// placement is the one stored here, at every time.
struct Camera {
    bool fromFile = false;
    int node = -1;  // the node it is attached to, or -1
    // Camera looks down its local -Z, +Y up (glTF convention). With a node: its placement at t = 0.
    glm::mat4 cameraToWorld{1.0f};
    float yfov = 0.8f;    // radians
    float aspect = 0.0f;  // 0 = use the output image's aspect
    float znear = 0.05f;
    float zfar = 1000.0f;  // glTF infinite projection -> a far distance from the scene bounds
};

enum class LightType { Spot, Directional, Point };

struct Light {
    bool fromFile = false;
    int node = -1;  // the node it is attached to (it sits at the node's origin and shines along its -Z), or -1
    LightType type = LightType::Spot;
    // World placement (with a node: at t = 0).
    glm::vec3 position{0.0f};                // unused for directional
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // unit, the direction light travels (unused for point)
    glm::vec3 color{1.0f};
    float intensity = 1.0f;       // candela for spot and point (W/sr-like), lux for directional (glTF units)
    float range = 0.0f;           // spot, point: 0 = infinite, else KHR_lights_punctual's range window
    float innerConeAngle = 0.0f;  // radians, spot only
    float outerConeAngle = 0.7853981f;
};

// The most lights a scene renders (each has its own shadow map, volumes and march; the temporal method's
// per-light work is bounded by it too). The loader warns about, and drops, the lights beyond it.
constexpr size_t kMaxLights = 8;

struct Medium {
    bool fromFile = false;
    glm::vec3 sigmaA{0.0f};  // absorption per scene unit
    glm::vec3 sigmaS{0.0f};  // scattering per scene unit
    float g = 0.0f;          // Henyey-Greenstein asymmetry, (-1, 1)
    glm::vec3 sigmaT() const { return sigmaA + sigmaS; }
};

// Something in the file that tavs does not render: reported, never dropped silently. `element` names
// it in the file ("materials[2].alphaMode"), `message` says what is ignored; both one line.
struct Warning {
    std::string element;
    std::string message;
    friend bool operator==(const Warning&, const Warning&) = default;
};

struct Scene {
    std::string sourcePath;
    std::vector<Warning> warnings;  // what the loader ignored, in file order
    std::vector<Mesh> meshes;
    std::vector<Image> images;  // the images the meshes' base-colour textures use
    std::vector<Node> nodes;
    std::vector<uint32_t> roots;
    std::vector<Animation> animations;
    Camera camera;
    // Every light, in node order; empty = no light (surfaces get ambient only, nothing scatters). A scene
    // built in code starts with one default light, which applyDefaults places when it is not from a file.
    std::vector<Light> lights{Light{}};
    Medium medium;
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};  // world AABB of all meshes at t = 0

    // Local transform of every node at time t (seconds; all animations play together and loop over
    // their own duration), then composed down the hierarchy into world transforms (one per node).
    std::vector<glm::mat4> worldTransforms(double t) const;
    bool hasMotion() const;  // any node is moving
    // The camera and light `index` at the node transforms `world` (worldTransforms(t)): attached ones
    // follow their node (the camera without the node's scale: the view stays rigid), the others are
    // returned as they are. Throws BadInput naming the node when its world matrix is not invertible.
    Camera cameraAt(const std::vector<glm::mat4>& world) const;
    Light lightAt(const std::vector<glm::mat4>& world, size_t index = 0) const;
    std::vector<Light> lightsAt(const std::vector<glm::mat4>& world) const;
};

// Instances to draw: (mesh, node) pairs in a stable order; moving ones are flagged.
struct DrawItem {
    uint32_t mesh = 0;
    uint32_t node = 0;
    bool moving = false;
};
std::vector<DrawItem> drawItems(const Scene& scene);

}  // namespace tavs::scene
