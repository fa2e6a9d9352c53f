#include "render/chain_display.h"

#include <tinyxml2.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include "mujoco/mjcf_builder.h"

namespace stratosat {

namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

[[noreturn]] void Fail(const std::string& what) {
  throw std::logic_error("ChainDisplayModel: " + what);
}

void Parse(XMLDocument& doc, const std::string& text, const char* which) {
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) {
    Fail(std::string("the ") + which + " MJCF does not parse");
  }
}

XMLElement* Child(XMLElement* parent, const char* tag, const char* which) {
  XMLElement* e = parent ? parent->FirstChildElement(tag) : nullptr;
  if (!e) Fail(std::string("the ") + which + " MJCF has no <" + tag + ">");
  return e;
}

// the first <body name="name"> below e (depth first)
XMLElement* FindBody(XMLElement* e, const char* name) {
  for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::strcmp(c->Name(), "body") != 0) continue;
    const char* n = c->Attribute("name");
    if (n && std::strcmp(n, name) == 0) return c;
    if (XMLElement* below = FindBody(c, name)) return below;
  }
  return nullptr;
}

bool HasNamedChild(XMLElement* parent, const char* tag, const char* name) {
  for (XMLElement* c = parent->FirstChildElement(tag); c; c = c->NextSiblingElement(tag)) {
    const char* n = c->Attribute("name");
    if (n && name && std::strcmp(n, name) == 0) return true;
  }
  return false;
}

// copies into `to` the children of `from` with one of the tags whose name `to` lacks
void AddMissing(XMLDocument& doc, XMLElement* from, XMLElement* to,
                std::initializer_list<const char*> tags) {
  for (XMLElement* c = from->FirstChildElement(); c; c = c->NextSiblingElement()) {
    bool wanted = false;
    for (const char* t : tags) wanted |= std::strcmp(c->Name(), t) == 0;
    if (!wanted || HasNamedChild(to, c->Name(), c->Attribute("name"))) continue;
    to->InsertEndChild(c->DeepClone(&doc));
  }
}

bool Same(const mjtNum* a, const mjtNum* b, int n) {
  for (int i = 0; i < n; ++i) {
    if (a[i] != b[i]) return false;
  }
  return true;
}

void CheckSameLayout(const mjModel* d, const mjModel* c) {
  if (d->nq != c->nq || d->nv != c->nv || d->nu != c->nu || d->na != c->na ||
      d->nbody != c->nbody || d->njnt != c->njnt) {
    Fail("the display model's sizes differ from the chain's");
  }
  for (int b = 0; b < c->nbody; ++b) {
    if (std::strcmp(mj_id2name(d, mjOBJ_BODY, b) ? mj_id2name(d, mjOBJ_BODY, b) : "",
                    mj_id2name(c, mjOBJ_BODY, b) ? mj_id2name(c, mjOBJ_BODY, b) : "") != 0 ||
        d->body_parentid[b] != c->body_parentid[b] ||
        !Same(d->body_pos + 3 * b, c->body_pos + 3 * b, 3) ||
        !Same(d->body_quat + 4 * b, c->body_quat + 4 * b, 4)) {
      Fail("body " + std::to_string(b) + " differs from the chain's");
    }
  }
  for (int j = 0; j < c->njnt; ++j) {
    if (d->jnt_type[j] != c->jnt_type[j] || d->jnt_bodyid[j] != c->jnt_bodyid[j] ||
        d->jnt_qposadr[j] != c->jnt_qposadr[j] || d->jnt_dofadr[j] != c->jnt_dofadr[j] ||
        !Same(d->jnt_axis + 3 * j, c->jnt_axis + 3 * j, 3) ||
        !Same(d->jnt_pos + 3 * j, c->jnt_pos + 3 * j, 3)) {
      Fail("joint " + std::to_string(j) + " differs from the chain's");
    }
  }
  if (!Same(d->qpos0, c->qpos0, c->nq)) Fail("qpos0 differs from the chain's");
}

}  // namespace

ModelPtr ChainDisplayModel(const Params& p, const ChainSpec& spec, const mjModel* chain) {
  if (!chain) Fail("no chain model");
  XMLDocument doc, rigid;
  Parse(doc, BuildChainMjcf(p, spec), "chain");
  Parse(rigid, BuildMjcf(p), "rigid");
  XMLElement* root = doc.RootElement();
  XMLElement* rroot = rigid.RootElement();
  // the rigid model's visual settings (headlight, quality) instead of the chain's
  XMLElement* visual = Child(rroot, "visual", "rigid")->DeepClone(&doc)->ToElement();
  XMLElement* old_visual = root->FirstChildElement("visual");
  if (old_visual) {
    root->InsertAfterChild(old_visual, visual);
    root->DeleteChild(old_visual);
  } else {
    root->InsertFirstChild(visual);
  }
  // the ground's texture and material, the ground plane, the sail's boom and rudder hinge
  AddMissing(doc, Child(rroot, "asset", "rigid"), Child(root, "asset", "chain"),
             {"texture", "material"});
  XMLElement* world = Child(root, "worldbody", "chain");
  AddMissing(doc, Child(rroot, "worldbody", "rigid"), world, {"geom"});
  XMLElement* rsail = FindBody(Child(rroot, "worldbody", "rigid"), mjcf_names::kSail);
  XMLElement* sail = FindBody(world, mjcf_names::kSail);
  if (!rsail || !sail) Fail("an MJCF has no body \"sail\"");
  AddMissing(doc, rsail, sail, {"geom", "site"});
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  ModelPtr m = LoadMjcfText(printer.CStr(), "the chain's display MJCF");
  CheckSameLayout(m.get(), chain);
  return m;
}

Overlay SegmentedOverlay(double t, const State& chord, const std::function<double(double)>& y_d,
                         double delta, std::vector<Vec3> nodes, double top_tension) {
  Overlay o;
  o.t = t;
  o.y = chord.q[kY];
  if (y_d) o.y_d = y_d(t);
  o.delta = delta;
  o.psi = chord.q[kPsi];
  o.tether_P = std::move(nodes);
  o.top_tension = top_tension;
  return o;
}

RenderSource ChainRenderSource(ChainSim& chain, const mjModel* display,
                               std::function<void(double)> advance,
                               std::function<double(double)> y_d) {
  RenderSource s;
  s.model = display;
  s.data = chain.data();
  s.time = [&chain] { return chain.time(); };
  s.advance = std::move(advance);
  s.overlay = [&chain, y_d = std::move(y_d)] {
    const State x = chain.Observe();
    return SegmentedOverlay(chain.time(), x, y_d, chain.Delta(), chain.NodePositions(),
                            chain.TopTension());
  };
  return s;
}

}  // namespace stratosat
