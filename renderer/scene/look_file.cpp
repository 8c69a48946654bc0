#include "scene/look_file.h"

#include "core/atomic_file.h"
#include "core/document_paths.h"
#include "core/file_names.h"
#include "core/input_file.h"
#include "core/json_fields.h"
#include "core/json_text.h"
#include "material/material_json.h"
#include "math/tonemap.h"

#include <algorithm>
#include <charconv>

namespace lookbench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Ranges, all finite. Coordinates in scene units (metres): far beyond any look-dev scene, yet small
// enough that squared distances stay finite in float. Angles as the editor keeps them (orbit() wraps
// yaw into (-360, 360), pitch stays within 89 degrees of level).
constexpr double kMaxCoordinate = 1e6;
constexpr double kMaxAngle = 360.0;
constexpr double kMaxPitch = 89.0;
constexpr double kMaxExposure = 30.0; // as `lookbench render --exposure`
constexpr double kMaxColour = 1000.0; // scene-linear colours may exceed 1 (an HDR background)
constexpr double kMaxLightIntensity = 1e6;
constexpr double kMinScale = 1e-6, kMaxScale = 1e6;
constexpr double kMinCameraPlane = 1e-6, kMaxCameraDistance = 1e8, kMaxFarPlane = 1e10;

template <typename E>
struct Named {
    E value;
    const char* name;
};
// Enum values as readable strings: the enumerator in kebab case.
constexpr Named<BackgroundMode> kBackgrounds[] = {{BackgroundMode::Environment, "environment"},
                                                  {BackgroundMode::BlurredEnvironment, "blurred-environment"},
                                                  {BackgroundMode::SolidColor, "solid-color"}};
constexpr Named<DisplayEncoding> kEncodings[] = {
    {DisplayEncoding::Srgb, "srgb"}, {DisplayEncoding::Gamma, "gamma"}, {DisplayEncoding::Ocio, "ocio"}};
constexpr Named<DisplayView> kViews[] = {
    {DisplayView::Image, "image"}, {DisplayView::FalseColour, "false-colour"}, {DisplayView::Clipping, "clipping"}};
constexpr Named<CompareView::Mode> kCompareModes[] = {
    {CompareView::Mode::Off, "off"}, {CompareView::Mode::Wipe, "wipe"}, {CompareView::Mode::Quad, "quad"}};

// 0.05, not 0.050000: a float in messages as the file would write it.
std::string shortText(float value)
{
    char buffer[32];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

// "a, b or c" for messages.
std::string alternatives(const std::vector<std::string>& names)
{
    std::string out;
    for (size_t i = 0; i < names.size(); ++i)
        out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    return out;
}

template <typename E, size_t N>
const char* nameOf(E value, const Named<E> (&names)[N])
{
    for (const auto& n : names)
        if (n.value == value)
            return n.name;
    return names[0].name; // unreachable for a valid enum value
}

// A string naming one of `names`.
const std::string* takeName(ObjectReader& r, const std::string& key)
{
    const json* v = r.take(key);
    if (!v)
        return nullptr;
    if (!v->is_string())
        throw FieldError{r.field(key), "expected a string, got " + jsonTypeName(*v)};
    return v->get_ptr<const std::string*>();
}

template <typename E, size_t N>
void enumeration(ObjectReader& r, const std::string& key, E& out, const Named<E> (&names)[N])
{
    const std::string* name = takeName(r, key);
    if (!name)
        return;
    std::vector<std::string> known;
    for (const auto& n : names) {
        if (*name == n.name) {
            out = n.value;
            return;
        }
        known.push_back(n.name);
    }
    throw FieldError{r.field(key), "unknown value \"" + *name + "\" (expected " + alternatives(known) + ")"};
}

void readTonemapper(ObjectReader& r, const std::string& key, Tonemapper& out)
{
    const std::string* name = takeName(r, key);
    if (!name)
        return;
    if (const auto t = tonemapperFromName(*name)) {
        out = *t;
        return;
    }
    std::vector<std::string> known;
    for (Tonemapper t : allTonemappers())
        known.emplace_back(tonemapperName(t));
    throw FieldError{r.field(key), "unknown tonemapper \"" + *name + "\" (expected " + alternatives(known) + ")"};
}

// A file path, made absolute against the look's folder; absent keeps `out`.
void readPath(ObjectReader& r, const std::string& key, std::string& out, const fs::path& folder)
{
    std::string written = out;
    r.string(key, written);
    if (written.find('\0') != std::string::npos)
        throw FieldError{r.field(key), "contains a NUL character"};
    out = resolveDocumentPath(written, folder);
}

// The object at `key`, read by `read(ObjectReader&)`; its unknown keys stay under `key` in the rest.
template <typename Read>
void section(ObjectReader& r, const std::string& key, Read&& read)
{
    const json* v = r.take(key);
    if (!v)
        return;
    if (!v->is_object())
        throw FieldError{r.field(key), "expected an object, got " + jsonTypeName(*v)};
    json rest = *v;
    ObjectReader inner(*v, rest, r.field(key) + ".");
    read(inner);
    if (!rest.empty())
        r.keep(key, std::move(rest));
}

// The array of at most `maxCount` objects at `key`, element i read by `read(i, ObjectReader&)`;
// unknown keys stay with their element's index.
template <typename Read>
void objectArray(ObjectReader& r, const std::string& key, size_t maxCount, const std::string& what, Read&& read)
{
    const json* v = r.take(key);
    if (!v)
        return;
    if (!v->is_array())
        throw FieldError{r.field(key), "expected an array, got " + jsonTypeName(*v)};
    if (v->size() > maxCount)
        throw FieldError{r.field(key), "at most " + std::to_string(maxCount) + " " + what + ", got " +
                                           std::to_string(v->size())};
    json rests = json::array();
    for (size_t i = 0; i < v->size(); ++i) {
        const json& element = (*v)[i];
        const std::string name = r.field(key) + "[" + std::to_string(i) + "]";
        if (!element.is_object())
            throw FieldError{name, "expected an object, got " + jsonTypeName(element)};
        json rest = element;
        ObjectReader inner(element, rest, name + ".");
        read(i, inner);
        rests.push_back(std::move(rest));
    }
    // Trailing elements with nothing unknown say nothing: the same unknown fields whatever the count.
    while (!rests.empty() && rests.back().empty())
        rests.erase(rests.size() - 1);
    if (!rests.empty())
        r.keep(key, std::move(rests));
}

void readTransform(ObjectReader& r, Transform& t)
{
    r.vector<3>("position", t.position, -kMaxCoordinate, kMaxCoordinate);
    r.vector<3>("rotationDegrees", t.rotationDegrees, -kMaxAngle, kMaxAngle);
    r.vector<3>("scale", t.scale, kMinScale, kMaxScale);
}

void readLight(ObjectReader& r, PointLight& l)
{
    r.boolean("enabled", l.enabled);
    r.vector<3>("position", l.position, -kMaxCoordinate, kMaxCoordinate);
    r.vector<3>("color", l.color, 0.0, kMaxColour);
    r.number("intensity", l.intensity, 0.0, kMaxLightIntensity);
    r.boolean("castsShadows", l.castsShadows); // issue 22
    r.number("size", l.size, 0.0, 100.0);
}

void readEnvironment(ObjectReader& r, EnvironmentSettings& e, const fs::path& folder)
{
    readPath(r, "hdriPath", e.hdriPath, folder);
    r.number("rotationDegrees", e.rotationDegrees, -kMaxAngle, kMaxAngle);
    r.number("exposureEV", e.exposureEV, -kMaxExposure, kMaxExposure);
    r.number("intensity", e.intensity, 0.0, kMaxColour);
    enumeration(r, "background", e.background, kBackgrounds);
    r.number("backgroundBlurRoughness", e.backgroundBlurRoughness, 0.0, 1.0);
    r.vector<3>("backgroundColor", e.backgroundColor, 0.0, kMaxColour);
    r.boolean("splitSun", e.splitSun);     // issue 22
    r.boolean("sunShadows", e.sunShadows); // issue 22
}

void readObjects(ObjectReader& r, SceneObjects& o, const fs::path& folder)
{
    r.boolean("showSphere", o.showSphere);
    r.boolean("showPlane", o.showPlane);
    r.boolean("showModel", o.showModel);
    section(r, "sphereTransform", [&](ObjectReader& t) { readTransform(t, o.sphereTransform); });
    section(r, "planeTransform", [&](ObjectReader& t) { readTransform(t, o.planeTransform); });
    section(r, "modelTransform", [&](ObjectReader& t) { readTransform(t, o.modelTransform); });
    readPath(r, "modelPath", o.modelPath, folder);
    r.boolean("applyMaterialToModel", o.applyMaterialToModel);
    r.boolean("shadowCatcher", o.shadowCatcher); // issue 22
}

void readCamera(ObjectReader& r, Camera& c)
{
    r.vector<3>("target", c.target, -kMaxCoordinate, kMaxCoordinate);
    r.number("distance", c.distance, kMinCameraPlane, kMaxCameraDistance);
    r.number("yawDegrees", c.yawDegrees, -kMaxAngle, kMaxAngle);
    r.number("pitchDegrees", c.pitchDegrees, -kMaxPitch, kMaxPitch);
    r.number("fovYDegrees", c.fovYDegrees, 1.0, 179.0);
    r.number("nearPlane", c.nearPlane, kMinCameraPlane, kMaxCameraDistance);
    r.number("farPlane", c.farPlane, kMinCameraPlane, kMaxFarPlane);
    if (!(c.nearPlane < c.farPlane))
        throw FieldError{r.field("farPlane"), "must be greater than nearPlane (" + shortText(c.nearPlane) +
                                                  "), got " + shortText(c.farPlane)};
}

void readDisplay(ObjectReader& r, DisplaySettings& d)
{
    r.number("exposureEV", d.exposureEV, -kMaxExposure, kMaxExposure);
    readTonemapper(r, "tonemapper", d.tonemapper);
    r.number("whitePoint", d.whitePoint, 1e-3, 1e6); // as `lookbench tonemap --white-point`
    enumeration(r, "encoding", d.encoding, kEncodings);
    r.number("gamma", d.gamma, tonemap::kMinGamma, tonemap::kMaxGamma);
    r.string("ocioDisplay", d.ocioDisplay);
    r.string("ocioView", d.ocioView);
    r.string("ocioLook", d.ocioLook);
    r.number("ocioGamma", d.ocioGamma, 0.1, 10.0);
    enumeration(r, "view", d.view, kViews);
    r.boolean("encode", d.encode);
}

void readCompare(ObjectReader& r, CompareView& c)
{
    enumeration(r, "mode", c.mode, kCompareModes);
    r.number("divider", c.divider, 0.0, 1.0);
    objectArray(r, "otherPanes", c.otherPanes.size(), "panes",
                [&](size_t i, ObjectReader& pane) { readDisplay(pane, c.otherPanes[i]); });
}

void readOptions(ObjectReader& r, RenderOptions& o)
{
    r.integer("msaaSamples", o.msaaSamples, 1, 8);
    if (o.msaaSamples != 1 && o.msaaSamples != 2 && o.msaaSamples != 4 && o.msaaSamples != 8)
        throw FieldError{r.field("msaaSamples"), "must be 1, 2, 4 or 8, got " + std::to_string(o.msaaSamples)};
    r.boolean("multiScatter", o.multiScatter);
    r.boolean("contactOcclusion", o.contactOcclusion); // issue 22
    r.boolean("sampledSpecular", o.sampledSpecular);
}

void readHeader(const json& root, json& rest)
{
    const auto version = root.find("schemaVersion");
    if (version == root.end())
        throw FieldError{"schemaVersion", "missing (a Lookbench look file starts with \"schemaVersion\": 1)"};
    const std::string newer = " is newer than this Lookbench reads (up to " + std::to_string(kLookSchemaVersion) +
                              "); update Lookbench";
    if (isHugeInteger(*version))
        throw FieldError{"schemaVersion", "an integer beyond 64 bits" + newer};
    if (!version->is_number_integer())
        throw FieldError{"schemaVersion", "expected an integer, got " + jsonTypeName(*version)};
    if (integerValue(*version) > kLookSchemaVersion)
        throw FieldError{"schemaVersion", "version " + integerText(*version) + newer};
    if (integerValue(*version) < 1)
        throw FieldError{"schemaVersion", "must be at least 1, got " + integerText(*version)};
    rest.erase("schemaVersion");

    // Without it a material file (which also has a schemaVersion) would read as a default look.
    const auto kind = root.find("kind");
    if (kind == root.end())
        throw FieldError{"kind", std::string("missing (a Lookbench look file has \"kind\": \"") + kLookKind +
                                     "\"; is this a material or another JSON file?)"};
    if (!kind->is_string())
        throw FieldError{"kind", "expected a string, got " + jsonTypeName(*kind)};
    if (kind->get<std::string>() != kLookKind)
        throw FieldError{"kind", "\"" + kind->get<std::string>() + "\" is not a look (expected \"" + kLookKind + "\")"};
    rest.erase("kind");
}

void readDocument(const json& root, LookDocument& doc, const fs::path& folder)
{
    if (!root.is_object())
        throw FieldError{"(document)", "expected a JSON object, got " + jsonTypeName(root)};
    json rest = root;
    readHeader(root, rest);
    SceneDescription& s = doc.scene;
    ObjectReader r(root, rest, "");
    readPath(r, "material", doc.materialPath, folder);
    section(r, "environment", [&](ObjectReader& e) { readEnvironment(e, s.environment, folder); });
    section(r, "camera", [&](ObjectReader& c) { readCamera(c, s.camera); });
    section(r, "light", [&](ObjectReader& l) { readLight(l, s.light); });
    objectArray(r, "extraLights", size_t(kMaxExtraPointLights), "extra lights", [&](size_t i, ObjectReader& l) {
        s.extraLights.resize(std::max(s.extraLights.size(), i + 1));
        readLight(l, s.extraLights[i]);
    });
    section(r, "objects", [&](ObjectReader& o) { readObjects(o, s.objects, folder); });
    section(r, "display", [&](ObjectReader& d) {
        readDisplay(d, s.display);
        readPath(d, "ocioConfig", doc.ocioConfigPath, folder);
    });
    section(r, "compare", [&](ObjectReader& c) { readCompare(c, s.compare); });
    section(r, "options", [&](ObjectReader& o) { readOptions(o, s.options); });
    doc.unknownFields = std::move(rest);
}

// Writing: every key, on top of the unknown fields of the same object.

json number(float v)
{
    return shortestDouble(v);
}

json vec3(const glm::vec3& v)
{
    return {shortestDouble(v.x), shortestDouble(v.y), shortestDouble(v.z)};
}

// parent[key] as an object, keeping the unknown keys already there.
json& objectIn(json& parent, const char* key)
{
    json& o = parent[key];
    if (!o.is_object())
        o = json::object();
    return o;
}

// `count` objects written by write(i, json&) over parent[key]'s unknown element i.
template <typename Write>
void arrayIn(json& parent, const char* key, size_t count, Write&& write)
{
    const json unknown = parent.contains(key) && parent[key].is_array() ? parent[key] : json::array();
    json out = json::array();
    for (size_t i = 0; i < count; ++i) {
        json element = i < unknown.size() && unknown[i].is_object() ? unknown[i] : json::object();
        write(i, element);
        out.push_back(std::move(element));
    }
    parent[key] = std::move(out);
}

void writeTransform(json& out, const Transform& t)
{
    out["position"] = vec3(t.position);
    out["rotationDegrees"] = vec3(t.rotationDegrees);
    out["scale"] = vec3(t.scale);
}

void writeLight(json& out, const PointLight& l)
{
    out["enabled"] = l.enabled;
    out["position"] = vec3(l.position);
    out["color"] = vec3(l.color);
    out["intensity"] = number(l.intensity);
    out["castsShadows"] = l.castsShadows; // issue 22
    out["size"] = number(l.size);
}

void writeDisplay(json& out, const DisplaySettings& d)
{
    out["exposureEV"] = number(d.exposureEV);
    out["tonemapper"] = std::string(tonemapperName(d.tonemapper));
    out["whitePoint"] = number(d.whitePoint);
    out["encoding"] = nameOf(d.encoding, kEncodings);
    out["gamma"] = number(d.gamma);
    out["ocioDisplay"] = d.ocioDisplay;
    out["ocioView"] = d.ocioView;
    out["ocioLook"] = d.ocioLook;
    out["ocioGamma"] = number(d.ocioGamma);
    out["view"] = nameOf(d.view, kViews);
    out["encode"] = d.encode;
}

} // namespace

bool LookDocument::sameContent(const LookDocument& other) const
{
    SceneDescription a = scene, b = other.scene;
    a.material = b.material = Material{};
    return a == b && materialPath == other.materialPath && ocioConfigPath == other.ocioConfigPath &&
           unknownFields == other.unknownFields;
}

bool hasLookFileExtension(const fs::path& path)
{
    return lowerExtension(path) == kLookFileExtension;
}

std::optional<LookDocument> parseLook(const std::string& text, const fs::path& sourcePath, std::string* error)
{
    const fs::path folder = fs::absolute(sourcePath).parent_path();
    LookDocument doc;
    if (!readJsonDocument(text, sourcePath.string(), "look", error,
                          [&](const json& root) { readDocument(root, doc, folder); }))
        return std::nullopt;
    doc.sourcePath = sourcePath;
    return doc;
}

std::optional<LookDocument> loadLook(const fs::path& path, std::string* error)
{
    std::string text;
    if (std::string why = readInputFile(path, InputKind::LookFile, text); !why.empty()) {
        if (error)
            *error = path.string() + ": " + why;
        return std::nullopt;
    }
    return parseLook(text, path, error);
}

std::string lookToJson(const LookDocument& document, const fs::path& folder)
{
    const fs::path base = fs::absolute(folder).lexically_normal();
    auto filePath = [&](const std::string& p) { return pathInsideOrAbsolute(p, base); };
    const SceneDescription& s = document.scene;
    json out = document.unknownFields.is_object() ? document.unknownFields : json::object();
    out["schemaVersion"] = kLookSchemaVersion;
    out["kind"] = kLookKind;
    out["material"] = filePath(document.materialPath);

    json& env = objectIn(out, "environment");
    env["hdriPath"] = filePath(s.environment.hdriPath);
    env["rotationDegrees"] = number(s.environment.rotationDegrees);
    env["exposureEV"] = number(s.environment.exposureEV);
    env["intensity"] = number(s.environment.intensity);
    env["background"] = nameOf(s.environment.background, kBackgrounds);
    env["backgroundBlurRoughness"] = number(s.environment.backgroundBlurRoughness);
    env["backgroundColor"] = vec3(s.environment.backgroundColor);
    env["splitSun"] = s.environment.splitSun;     // issue 22
    env["sunShadows"] = s.environment.sunShadows; // issue 22

    json& camera = objectIn(out, "camera");
    camera["target"] = vec3(s.camera.target);
    camera["distance"] = number(s.camera.distance);
    camera["yawDegrees"] = number(s.camera.yawDegrees);
    camera["pitchDegrees"] = number(s.camera.pitchDegrees);
    camera["fovYDegrees"] = number(s.camera.fovYDegrees);
    camera["nearPlane"] = number(s.camera.nearPlane);
    camera["farPlane"] = number(s.camera.farPlane);

    writeLight(objectIn(out, "light"), s.light);
    arrayIn(out, "extraLights", s.extraLights.size(),
            [&](size_t i, json& light) { writeLight(light, s.extraLights[i]); });

    json& objects = objectIn(out, "objects");
    objects["showSphere"] = s.objects.showSphere;
    objects["showPlane"] = s.objects.showPlane;
    objects["showModel"] = s.objects.showModel;
    writeTransform(objectIn(objects, "sphereTransform"), s.objects.sphereTransform);
    writeTransform(objectIn(objects, "planeTransform"), s.objects.planeTransform);
    writeTransform(objectIn(objects, "modelTransform"), s.objects.modelTransform);
    objects["modelPath"] = filePath(s.objects.modelPath);
    objects["applyMaterialToModel"] = s.objects.applyMaterialToModel;
    objects["shadowCatcher"] = s.objects.shadowCatcher; // issue 22

    json& display = objectIn(out, "display");
    writeDisplay(display, s.display);
    display["ocioConfig"] = filePath(document.ocioConfigPath);

    json& compare = objectIn(out, "compare");
    compare["mode"] = nameOf(s.compare.mode, kCompareModes);
    compare["divider"] = number(s.compare.divider);
    arrayIn(compare, "otherPanes", s.compare.otherPanes.size(),
            [&](size_t i, json& pane) { writeDisplay(pane, s.compare.otherPanes[i]); });

    json& options = objectIn(out, "options");
    options["msaaSamples"] = s.options.msaaSamples;
    options["multiScatter"] = s.options.multiScatter;
    options["contactOcclusion"] = s.options.contactOcclusion; // issue 22
    options["sampledSpecular"] = s.options.sampledSpecular;
    return out.dump(2) + "\n";
}

std::string saveLook(const LookDocument& document, const fs::path& path)
{
    const std::string text = lookToJson(document, fs::absolute(path).parent_path());
    // Never write a file this reader would refuse: the value outside its range is named instead.
    std::string error;
    if (!parseLook(text, path, &error))
        return error + " (not saved)";
    return writeFileAtomically(path, text);
}

} // namespace lookbench
