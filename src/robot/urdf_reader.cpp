// URDF -> tree of merged rigid bodies.
//
// Two passes: a structural pass over the XML (TinyXML, which urdfdom itself uses) that checks
// what urdfdom either does not check (a link with two parent joints) or reports only on the
// console (malformed XML, missing elements, unknown joint types, several roots, cycles), with line
// numbers; then urdfdom's parser for the values, and the conversion into bodies.
#include <console_bridge/console.h>
#include <tinyxml.h>

#include <urdf_parser/urdf_parser.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <mutex>
#include <set>

#include "inertia_math.hpp"
#include "orbitank/common/error.hpp"
#include "urdf_reader.hpp"

namespace orbitank::detail {
namespace {

struct XmlLink {
  std::string name;
  int line = 0;
};
struct XmlJoint {
  std::string name, type, parent, child;
  int line = 0;
  int order = 0;  // declaration order
};

std::string Where(const std::string& file, int line) { return Concat(file, ":", line); }

const char* Attr(const TiXmlElement* e, const char* name) { return e->Attribute(name); }

// Checks that attribute `attr` of `e` (if present) holds `count` finite numbers.
void CheckNumbers(const TiXmlElement* e, const char* attr, int count, const std::string& file,
                  const std::string& owner) {
  const char* text = e->Attribute(attr);
  if (text == nullptr) return;
  const char* p = text;
  int n = 0;
  for (;;) {
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
    if (*p == '\0') break;
    char* end = nullptr;
    const double x = std::strtod(p, &end);
    ORBITANK_THROW_UNLESS(
        end != p && std::isfinite(x) &&
            (*end == '\0' || *end == ' ' || *end == '\t' || *end == '\n' || *end == '\r'),
        Where(file, e->Row()), ": ", owner, ": <", e->ValueStr(), "> attribute '", attr, "' = '",
        text, "' is not ", count == 1 ? "a finite number" : Concat(count, " finite numbers"));
    ++n;
    p = end;
  }
  ORBITANK_THROW_UNLESS(n == count, Where(file, e->Row()), ": ", owner, ": <", e->ValueStr(),
                        "> attribute '", attr, "' = '", text, "' must hold ", count,
                        count == 1 ? " number" : " numbers");
}

void CheckOrigin(const TiXmlElement* parent, const std::string& file, const std::string& owner) {
  if (const TiXmlElement* o = parent->FirstChildElement("origin")) {
    CheckNumbers(o, "xyz", 3, file, owner);
    CheckNumbers(o, "rpy", 3, file, owner);
  }
}

// Checks one <inertial> element for the children and attributes urdfdom needs.
void CheckInertialElement(const TiXmlElement* inertial, const std::string& file,
                          const std::string& link) {
  const TiXmlElement* mass = inertial->FirstChildElement("mass");
  ORBITANK_THROW_UNLESS(mass != nullptr, Where(file, inertial->Row()), ": link '", link,
                        "': <inertial> has no <mass> element");
  ORBITANK_THROW_UNLESS(Attr(mass, "value") != nullptr, Where(file, mass->Row()), ": link '", link,
                        "': <mass> has no 'value' attribute");
  const std::string owner = Concat("link '", link, "'");
  CheckNumbers(mass, "value", 1, file, owner);
  CheckOrigin(inertial, file, owner);
  const TiXmlElement* inertia = inertial->FirstChildElement("inertia");
  ORBITANK_THROW_UNLESS(inertia != nullptr, Where(file, inertial->Row()), ": link '", link,
                        "': <inertial> has no <inertia> element (missing inertia)");
  for (const char* a : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
    ORBITANK_THROW_UNLESS(Attr(inertia, a) != nullptr, Where(file, inertia->Row()), ": link '",
                          link, "': <inertia> has no '", a, "' attribute");
    CheckNumbers(inertia, a, 1, file, owner);
  }
}

// One <joint> element: name (unique), supported type, parent and child links that exist, origin,
// axis and limits.
XmlJoint CheckJoint(const TiXmlElement* e, int order, const std::map<std::string, XmlLink>& links,
                    std::map<std::string, int>* joint_line, const std::string& file) {
  XmlJoint j;
  j.line = e->Row();
  j.order = order;
  const char* name = Attr(e, "name");
  ORBITANK_THROW_UNLESS(name != nullptr && *name != '\0', Where(file, j.line),
                        ": <joint> without a 'name' attribute");
  j.name = name;
  auto [it, inserted] = joint_line->emplace(j.name, j.line);
  ORBITANK_THROW_UNLESS(inserted, Where(file, j.line), ": joint '", j.name,
                        "' is defined twice (first at line ", it->second, ")");
  const char* type = Attr(e, "type");
  ORBITANK_THROW_UNLESS(type != nullptr, Where(file, j.line), ": joint '", j.name,
                        "' has no 'type' attribute");
  j.type = type;
  ORBITANK_THROW_UNLESS(j.type != "floating" && j.type != "planar", Where(file, j.line),
                        ": joint '", j.name, "': type '", j.type,
                        "' is not supported inside the tree (only the base may float; "
                        "use revolute, continuous, prismatic or fixed)");
  ORBITANK_THROW_UNLESS(
      j.type == "revolute" || j.type == "continuous" || j.type == "prismatic" || j.type == "fixed",
      Where(file, j.line), ": joint '", j.name, "': unknown joint type '", j.type,
      "' (expected revolute, continuous, prismatic or fixed)");
  const TiXmlElement* parent = e->FirstChildElement("parent");
  const TiXmlElement* child = e->FirstChildElement("child");
  ORBITANK_THROW_UNLESS(parent != nullptr && Attr(parent, "link") != nullptr, Where(file, j.line),
                        ": joint '", j.name, "' has no <parent link=\"...\"/>");
  ORBITANK_THROW_UNLESS(child != nullptr && Attr(child, "link") != nullptr, Where(file, j.line),
                        ": joint '", j.name, "' has no <child link=\"...\"/>");
  j.parent = Attr(parent, "link");
  j.child = Attr(child, "link");
  ORBITANK_THROW_UNLESS(links.count(j.parent) != 0, Where(file, parent->Row()), ": joint '", j.name,
                        "': parent link '", j.parent, "' is not defined");
  ORBITANK_THROW_UNLESS(links.count(j.child) != 0, Where(file, child->Row()), ": joint '", j.name,
                        "': child link '", j.child, "' is not defined");
  ORBITANK_THROW_UNLESS(j.parent != j.child, Where(file, j.line), ": joint '", j.name,
                        "' connects link '", j.parent, "' to itself (not a tree)");
  const std::string owner = Concat("joint '", j.name, "'");
  CheckOrigin(e, file, owner);
  if (const TiXmlElement* axis = e->FirstChildElement("axis")) {
    CheckNumbers(axis, "xyz", 3, file, owner);
  }
  if (const TiXmlElement* limit = e->FirstChildElement("limit")) {
    for (const char* a : {"lower", "upper", "effort", "velocity"}) {
      CheckNumbers(limit, a, 1, file, owner);
    }
  }
  if (j.type != "fixed") {
    ORBITANK_THROW_UNLESS(j.type == "continuous" || e->FirstChildElement("limit") != nullptr,
                          Where(file, j.line), ": joint '", j.name, "' (", j.type,
                          ") has no <limit> element");
  }
  return j;
}

// Structural pass; returns the joints in declaration order (for a stable depth-first numbering).
std::vector<XmlJoint> CheckStructure(const std::string& xml, const std::string& file) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str(), nullptr, TIXML_ENCODING_UTF8);
  ORBITANK_THROW_UNLESS(!doc.Error(), file, ":", doc.ErrorRow(), ":", doc.ErrorCol(),
                        ": malformed XML: ", doc.ErrorDesc());
  const TiXmlElement* robot = doc.RootElement();
  ORBITANK_THROW_UNLESS(robot != nullptr, file, ": malformed XML: the document is empty");
  ORBITANK_THROW_UNLESS(robot->ValueStr() == "robot", Where(file, robot->Row()),
                        ": the root element is <", robot->ValueStr(), ">, expected <robot>");

  std::map<std::string, XmlLink> links;
  for (const TiXmlElement* e = robot->FirstChildElement("link"); e;
       e = e->NextSiblingElement("link")) {
    const char* name = Attr(e, "name");
    ORBITANK_THROW_UNLESS(name != nullptr && *name != '\0', Where(file, e->Row()),
                          ": <link> without a 'name' attribute");
    auto [it, inserted] = links.emplace(name, XmlLink{name, e->Row()});
    ORBITANK_THROW_UNLESS(inserted, Where(file, e->Row()), ": link '", name,
                          "' is defined twice (first at line ", it->second.line, ")");
    if (const TiXmlElement* inertial = e->FirstChildElement("inertial")) {
      CheckInertialElement(inertial, file, name);
    }
  }
  ORBITANK_THROW_UNLESS(!links.empty(), Where(file, robot->Row()), ": <robot> has no <link>");

  std::vector<XmlJoint> joints;
  std::map<std::string, int> joint_line;
  std::map<std::string, const XmlJoint*> parent_joint_of;  // child link -> joint
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint")) {
    joints.push_back(CheckJoint(e, static_cast<int>(joints.size()), links, &joint_line, file));
  }
  for (const XmlJoint& j : joints) {
    auto [it, inserted] = parent_joint_of.emplace(j.child, &j);
    ORBITANK_THROW_UNLESS(inserted, Where(file, j.line), ": link '", j.child,
                          "' has two parent joints, '", it->second->name, "' (line ",
                          it->second->line, ") and '", j.name,
                          "' (not a tree: closed kinematic loops are not supported)");
  }
  std::vector<std::string> roots;
  for (const auto& [name, link] : links) {
    if (parent_joint_of.count(name) == 0) roots.push_back(name);
  }
  ORBITANK_THROW_UNLESS(!roots.empty(), file,
                        ": no root link: every link has a parent joint, so the joints form a "
                        "cycle (not a tree)");
  if (roots.size() > 1) {
    std::string list;
    for (const auto& r : roots)
      list +=
          (list.empty() ? "'" : ", '") + r + "' (line " + std::to_string(links.at(r).line) + ")";
    throw ConfigError(Concat(file, ": ", roots.size(), " root links ", list,
                             ": a URDF must be one connected tree with a single root"));
  }
  // With one parent per link and a single root, a link unreachable from the root lies on a cycle.
  std::map<std::string, std::vector<const XmlJoint*>> children;
  for (const XmlJoint& j : joints) children[j.parent].push_back(&j);
  std::set<std::string> reached{roots[0]};
  std::vector<std::string> stack{roots[0]};
  while (!stack.empty()) {
    const std::string l = stack.back();
    stack.pop_back();
    for (const XmlJoint* j : children[l]) {
      if (reached.insert(j->child).second) stack.push_back(j->child);
    }
  }
  for (const XmlJoint& j : joints) {
    ORBITANK_THROW_UNLESS(reached.count(j.child) != 0, Where(file, j.line), ": joint '", j.name,
                          "' is part of a cycle (link '", j.child,
                          "' is not reachable from the root link '", roots[0], "'; not a tree)");
  }
  return joints;
}

// Collects urdfdom's console messages so they end up in the exception instead of on stderr.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

urdf::ModelInterfaceSharedPtr ParseWithUrdfdom(const std::string& xml, const std::string& file) {
  static std::mutex mutex;  // console_bridge's handler is global
  std::lock_guard<std::mutex> lock(mutex);
  CapturingHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  std::string what;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    what = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  ORBITANK_THROW_UNLESS(model != nullptr, file, ": URDF parser (urdfdom) rejected the file: ",
                        handler.text().empty() ? what : handler.text());
  return model;
}

Isometry3 ToIsometry(const urdf::Pose& p) {
  Isometry3 X = Isometry3::Identity();
  Quaternion quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  X.linear() = quat.normalized().toRotationMatrix();
  X.translation() = Vector3(p.position.x, p.position.y, p.position.z);
  return X;
}

bool Finite(double x) { return std::isfinite(x); }

// The mass properties of one URDF link in its own link frame (zero if it has no <inertial>).
BodyInertia LinkInertia(const urdf::Link& link, const std::string& file) {
  BodyInertia b;
  if (!link.inertial) return b;
  const urdf::Inertial& in = *link.inertial;
  ORBITANK_THROW_UNLESS(Finite(in.mass) && in.mass > 0.0, file, ": link '", link.name,
                        "': <mass value=\"", in.mass, "\"/> must be > 0");
  Matrix3 I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const std::string problem = InertiaProblem(I);
  ORBITANK_THROW_UNLESS(problem.empty(), file, ": link '", link.name, "': <inertia>: ", problem);
  b.mass = in.mass;
  b.com = Vector3::Zero();
  b.inertia_com = I;
  // The inertia is given about the COM in the (possibly rotated) inertial frame.
  return TransformInertia(ToIsometry(in.origin), b);
}

class TreeBuilder {
 public:
  TreeBuilder(const urdf::ModelInterface& model, const std::vector<XmlJoint>& xml_joints,
              const std::string& file)
      : model_(model), file_(file) {
    for (const XmlJoint& j : xml_joints) order_[j.name] = j.order;
  }

  UrdfTree Build() {
    tree_.robot_name = model_.getName();
    const urdf::LinkConstSharedPtr root = model_.getRoot();
    ORBITANK_THROW_UNLESS(root != nullptr, file_, ": no root link");
    UrdfBody base;
    base.name = root->name;
    tree_.bodies.push_back(base);
    accumulators_.emplace_back();
    Visit(*root, 0, Isometry3::Identity());
    for (std::size_t i = 0; i < tree_.bodies.size(); ++i) {
      tree_.bodies[i].inertia = accumulators_[i].Result();
    }
    return std::move(tree_);
  }

 private:
  // Adds `link` (whose frame is X_BL in body `body`) and, recursively, everything below it.
  void Visit(const urdf::Link& link, int body, const Isometry3& X_BL) {
    tree_.link_frames.push_back(UrdfLinkFrame{link.name, body, X_BL});
    tree_.bodies[body].merged_links.push_back(link.name);
    accumulators_[body].Add(TransformInertia(X_BL, LinkInertia(link, file_)));

    std::vector<urdf::JointSharedPtr> joints = link.child_joints;
    std::sort(joints.begin(), joints.end(), [this](const auto& a, const auto& b) {
      return order_.at(a->name) < order_.at(b->name);
    });
    for (const urdf::JointSharedPtr& joint : joints) {
      const urdf::LinkConstSharedPtr child = model_.getLink(joint->child_link_name);
      const Isometry3 X_LC = ToIsometry(joint->parent_to_joint_origin_transform);
      if (joint->type == urdf::Joint::FIXED) {
        Visit(*child, body, X_BL * X_LC);
        continue;
      }
      UrdfBody b;
      b.name = child->name;
      b.parent = body;
      b.joint_name = joint->name;
      b.X_PJ = X_BL * X_LC;
      const Vector3 axis(joint->axis.x, joint->axis.y, joint->axis.z);
      ORBITANK_THROW_UNLESS(axis.allFinite() && axis.norm() > 1e-9, file_, ": joint '", joint->name,
                            "': <axis xyz> must be a non-zero vector");
      b.axis = axis.normalized();
      const double inf = std::numeric_limits<double>::infinity();
      switch (joint->type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
          b.joint_type = JointType::kRevolute;
          break;
        case urdf::Joint::PRISMATIC:
          b.joint_type = JointType::kPrismatic;
          break;
        default:
          throw ConfigError(Concat(file_, ": joint '", joint->name, "': unsupported joint type"));
      }
      b.lower = -inf;
      b.upper = inf;
      b.velocity = inf;
      b.effort = inf;
      if (joint->limits) {
        const urdf::JointLimits& l = *joint->limits;
        if (joint->type != urdf::Joint::CONTINUOUS) {
          b.lower = l.lower;
          b.upper = l.upper;
          ORBITANK_THROW_UNLESS(Finite(l.lower) && Finite(l.upper) && l.lower <= l.upper, file_,
                                ": joint '", joint->name, "': <limit lower=\"", l.lower,
                                "\" upper=\"", l.upper, "\"> needs lower <= upper");
        }
        // URDF limits of 0 mean "not given" for continuous joints; elsewhere they are an error.
        if (l.velocity > 0.0) b.velocity = l.velocity;
        if (l.effort > 0.0) b.effort = l.effort;
        ORBITANK_THROW_UNLESS(
            joint->type == urdf::Joint::CONTINUOUS || (l.velocity > 0.0 && l.effort > 0.0), file_,
            ": joint '", joint->name, "': <limit effort=\"", l.effort, "\" velocity=\"", l.velocity,
            "\"> must both be > 0");
      }
      const int index = static_cast<int>(tree_.bodies.size());
      tree_.bodies.push_back(b);
      accumulators_.emplace_back();
      Visit(*child, index, Isometry3::Identity());
    }
  }

  const urdf::ModelInterface& model_;
  const std::string& file_;
  std::map<std::string, int> order_;
  UrdfTree tree_;
  std::vector<InertiaAccumulator> accumulators_;
};

}  // namespace

UrdfTree ReadUrdf(std::string_view xml_view, const std::string& file) {
  const std::string xml(xml_view);
  const std::vector<XmlJoint> joints = CheckStructure(xml, file);
  const urdf::ModelInterfaceSharedPtr model = ParseWithUrdfdom(xml, file);
  UrdfTree tree = TreeBuilder(*model, joints, file).Build();
  for (std::size_t i = 1; i < tree.bodies.size(); ++i) {
    const UrdfBody& b = tree.bodies[i];
    ORBITANK_THROW_UNLESS(b.inertia.mass > 0.0, file, ": link '", b.name, "' (moved by joint '",
                          b.joint_name,
                          "') has no mass: no <inertial> on it or on the links fixed to it "
                          "(missing inertia)");
    const std::string problem = InertiaProblem(b.inertia.inertia_com);
    ORBITANK_THROW_UNLESS(problem.empty(), file, ": link '", b.name,
                          "' (with links fixed to it): ", problem,
                          " (missing or degenerate inertia)");
  }
  return tree;
}

}  // namespace orbitank::detail
