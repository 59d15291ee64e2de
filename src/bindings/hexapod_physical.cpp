// walker._core.hexapod, the physical machine: PhysicalHexapod (plain data of hexapod.md §6–§7),
// msu_hexapod (the paper's section-5 machine with the §6.6 modelling choices as parameters),
// leg_stance (§6.2), build_model (§6.3–§6.4 → SmallMotionModel) and stability_map (§6.5) over
// reach × depth across threads with the GIL released and an optional progress callback.
// Bound after bind_hexapod (SmallMotionModel is registered there).
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <limits>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "walker/error.hpp"
#include "walker/hexapod/physical_model.hpp"
#include "walker/hexapod/stability_map.hpp"

namespace py = pybind11;
namespace wh = walker::hexapod;

namespace walker::bindings {
namespace {

wh::KneeBranch knee_branch(const std::string& s, const char* where) {
  if (s == "up") return wh::KneeBranch::Up;
  if (s == "down") return wh::KneeBranch::Down;
  fail<InvalidArgument>(arg_context(where, "knee"), "must be 'up' or 'down', got '", s, "'");
}

const char* knee_name(wh::KneeBranch k) { return k == wh::KneeBranch::Up ? "up" : "down"; }

wh::SensorModel sensor_model(const std::string& s, const char* where) {
  if (s == "shank") return wh::SensorModel::ShankDiagonal;
  if (s == "joints") return wh::SensorModel::JointCompliance;
  fail<InvalidArgument>(arg_context(where, "sensor"),
                        "must be 'shank' (diagonal in the shank frame) or 'joints' (compliance in the joints), got '", s,
                        "'");
}

std::vector<int> leg_list(py::handle obj, const char* where, const char* name) {
  std::vector<int> out;
  if (obj.is_none()) return out;  // None: every leg (C++: an empty list)
  const Eigen::VectorXd v = as_vector(obj, where, name);
  require(v.size() > 0, arg_context(where, name), "is empty (give None for every leg, or at least 3 leg indices)");
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    require(v[i] == std::floor(v[i]), arg_context(where, name), "entry ", i, " is not an integer leg index");
    out.push_back(static_cast<int>(v[i]));
  }
  return out;
}

/// (G, rows, cols) array from a vector of equally sized matrices.
py::array_t<double> stack(const std::vector<Eigen::MatrixXd>& v) {
  const py::ssize_t G = static_cast<py::ssize_t>(v.size());
  const py::ssize_t R = G ? v[0].rows() : 0, C = G ? v[0].cols() : 0;
  py::array_t<double> out({G, R, C});
  auto a = out.mutable_unchecked<3>();
  for (py::ssize_t g = 0; g < G; ++g)
    for (py::ssize_t i = 0; i < R; ++i)
      for (py::ssize_t j = 0; j < C; ++j) a(g, i, j) = v[static_cast<std::size_t>(g)](i, j);
  return out;
}

// The names of StabilityMap's per-gain arrays and the MapOutputs flag that computes each
// (fast_rho and fast_rho_scalar come from one computation, as slow_rho and slow_rho_scalar).
struct MapArray {
  const char* name;
  bool wh::MapOutputs::*flag;
  std::vector<Eigen::MatrixXd> wh::StabilityMap::*data;
  const char* doc;
};
constexpr MapArray kMapArrays[] = {
    {"stability_degree", &wh::MapOutputs::stability_degree, &wh::StabilityMap::stability_degree,
     "(gains, depth, reach): delta of the full system (1.6) [1/s] (> 0: stable)."},
    {"fast_degree", &wh::MapOutputs::fast_degree, &wh::StabilityMap::fast_degree,
     "(gains, depth, reach): -max Re w of the fast problem (2.4) [1/s]."},
    {"slow_degree", &wh::MapOutputs::slow_degree, &wh::StabilityMap::slow_degree,
     "(gains, depth, reach): -max Re z of the slow problem (2.10) [1/s] (finite roots)."},
    {"fast_rho", &wh::MapOutputs::fast_rho, &wh::StabilityMap::fast_rho,
     "(gains, depth, reach): rho of the fast condition (2.7), matrix form (> 1: holds)."},
    {"fast_rho_scalar", &wh::MapOutputs::fast_rho, &wh::StabilityMap::fast_rho_scalar,
     "(gains, depth, reach): rho_scalar of (2.7) (> 1: holds)."},
    {"slow_rho", &wh::MapOutputs::slow_rho, &wh::StabilityMap::slow_rho,
     "(gains, depth, reach): rho of the slow condition (2.12) with ell (> 1: holds)."},
    {"slow_rho_scalar", &wh::MapOutputs::slow_rho, &wh::StabilityMap::slow_rho_scalar,
     "(gains, depth, reach): rho_scalar of (2.12) (> 1: holds)."},
    {"fast_exact", &wh::MapOutputs::fast_exact, &wh::StabilityMap::fast_exact,
     "(gains, depth, reach): 1 where every eigenvector passes b^2 p > e^2 a for (2.7)."},
    {"slow_exact", &wh::MapOutputs::slow_exact, &wh::StabilityMap::slow_exact,
     "(gains, depth, reach): the same exact test for (2.12)."},
    {"Ps_min_eig", &wh::MapOutputs::Ps_min_eig, &wh::StabilityMap::Ps_min_eig,
     "(gains, depth, reach): lambda_min sym(A_q + k A_F) (scaled by ell)."}};

std::string map_array_names() {
  std::string all;
  for (const MapArray& a : kMapArrays) all += std::string(all.empty() ? "" : ", ") + a.name;
  return all;
}

/// outputs=None: everything; else a sequence of array names (a single name is taken as one).
wh::MapOutputs map_outputs(py::handle obj, const char* where) {
  if (obj.is_none()) return {};
  wh::MapOutputs o = wh::MapOutputs::none();
  std::vector<py::handle> items;
  if (py::isinstance<py::str>(obj)) {
    items.push_back(obj);
  } else {
    as_sequence(obj, where, "outputs", "output names");
    for (py::handle h : obj) items.push_back(h);
  }
  require(!items.empty(), arg_context(where, "outputs"), "is empty (None computes every output; names: ",
          map_array_names(), ")");
  for (py::handle h : items) {
    require(py::isinstance<py::str>(h), arg_context(where, "outputs"), "entries must be output names (",
            map_array_names(), "), got a ", std::string(py::str(py::type::handle_of(h).attr("__name__"))));
    const std::string name = h.cast<std::string>();
    bool found = false;
    for (const MapArray& a : kMapArrays)
      if (name == a.name) {
        o.*(a.flag) = true;
        found = true;
      }
    require(found, arg_context(where, "outputs"), "unknown output '", name, "' (names: ", map_array_names(), ")");
  }
  return o;
}

/// The per-gain array `name` of a map, or AttributeError naming the outputs argument when it was
/// not computed.
py::array_t<double> map_array(const wh::StabilityMap& s, const MapArray& a) {
  if (!(s.outputs.*(a.flag)))
    throw py::attribute_error(std::string("StabilityMap.") + a.name +
                              " was not computed: stability_map(..., outputs=[...]) did not ask for '" +
                              a.name + "' (see StabilityMap.outputs)");
  return stack(s.*(a.data));
}

py::dict stance_dict(const wh::LegStance& s) {
  py::dict d;
  d["reach"] = s.reach;
  d["depth"] = s.depth;
  d["foot"] = s.foot;
  d["p1"] = s.p1;
  d["p2"] = s.p2;
  d["p3"] = s.p3;
  d["theta"] = s.theta;
  d["Jf"] = s.Jf;
  d["s"] = s.s;
  d["d_axis"] = s.d_axis;
  d["d_out"] = s.d_out;
  d["d_in"] = s.d_in;
  return d;
}

py::tuple leg_state(const wh::PhysicalLeg& l) {
  return py::make_tuple(Eigen::Vector3d(l.suspension), l.side, l.l0, l.l1, l.l2, l.m1, l.m2, l.m3, l.M1, l.M2, l.M3,
                        Eigen::Vector3d(l.gear), l.rotor_inertia, l.gamma0, l.b0, l.l0_elevation);
}

wh::PhysicalLeg leg_from_state(const py::tuple& t) {
  require<DimensionError>(t.size() == 16, "PhysicalLeg: bad pickle state (", t.size(), " fields)");
  wh::PhysicalLeg l;
  l.suspension = t[0].cast<Eigen::Vector3d>();
  l.side = t[1].cast<double>();
  l.l0 = t[2].cast<double>();
  l.l1 = t[3].cast<double>();
  l.l2 = t[4].cast<double>();
  l.m1 = t[5].cast<double>();
  l.m2 = t[6].cast<double>();
  l.m3 = t[7].cast<double>();
  l.M1 = t[8].cast<double>();
  l.M2 = t[9].cast<double>();
  l.M3 = t[10].cast<double>();
  l.gear = t[11].cast<Eigen::Vector3d>();
  l.rotor_inertia = t[12].cast<double>();
  l.gamma0 = t[13].cast<double>();
  l.b0 = t[14].cast<double>();
  l.l0_elevation = t[15].cast<double>();
  return l;
}

}  // namespace

void bind_hexapod_physical(py::module_& m) {
  py::class_<wh::PhysicalLeg>(m, "PhysicalLeg", "One leg of the physical machine (hexapod.md §6.1, §7), SI units.")
      .def_readonly("suspension", &wh::PhysicalLeg::suspension, "Suspension point s_i (joint 1), body frame (3,) [m].")
      .def_readonly("side", &wh::PhysicalLeg::side, "sigma_i = +1 (left) or -1 (right): the outward direction e_o = (0, sigma, 0).")
      .def_readonly("l0", &wh::PhysicalLeg::l0, "Length of link l0 [m] (>= 0).")
      .def_readonly("l1", &wh::PhysicalLeg::l1, "Length of link l1 (thigh) [m] (> 0).")
      .def_readonly("l2", &wh::PhysicalLeg::l2, "Length of link l2 (shank) [m] (> 0).")
      .def_readonly("m1", &wh::PhysicalLeg::m1, "Rod mass of link l0 [kg].")
      .def_readonly("m2", &wh::PhysicalLeg::m2, "Rod mass of link l1 [kg].")
      .def_readonly("m3", &wh::PhysicalLeg::m3, "Rod mass of link l2 [kg].")
      .def_readonly("M1", &wh::PhysicalLeg::M1, "Point mass at joint 1 [kg].")
      .def_readonly("M2", &wh::PhysicalLeg::M2, "Point mass at joint 2 [kg].")
      .def_readonly("M3", &wh::PhysicalLeg::M3, "Point mass at joint 3 [kg].")
      .def_readonly("gear", &wh::PhysicalLeg::gear, "Gear ratios n_1..n_3 (3,) (dimensionless, > 0).")
      .def_readonly("rotor_inertia", &wh::PhysicalLeg::rotor_inertia, "Rotor inertia J [kg m^2] (rotor spin n_j theta_j').")
      .def_readonly("gamma0", &wh::PhysicalLeg::gamma0, "Servo stiffness per unit gear: gamma_j = n_j gamma0 [N m/rad].")
      .def_readonly("b0", &wh::PhysicalLeg::b0, "Motor damping per unit gear^2: b_j = n_j^2 b0 [N m s/rad].")
      .def_readonly("l0_elevation", &wh::PhysicalLeg::l0_elevation, "Elevation epsilon of link l0 above the horizontal [rad] (§6.6).")
      .def(py::pickle([](const wh::PhysicalLeg& l) { return leg_state(l); },
                      [](const py::tuple& t) { return leg_from_state(t); }))
      .def("__repr__", [](const wh::PhysicalLeg& l) {
        return "PhysicalLeg(suspension=" + repr_array(l.suspension) + ", side=" + repr_num(l.side) +
               ", l0=" + repr_num(l.l0) + ", l1=" + repr_num(l.l1) + ", l2=" + repr_num(l.l2) +
               ", rotor_inertia=" + repr_num(l.rotor_inertia) + ", gamma0=" + repr_num(l.gamma0) +
               ", b0=" + repr_num(l.b0) + ")";
      });

  py::class_<wh::PhysicalHexapod>(m, "PhysicalHexapod",
                                  "A walking machine described physically (hexapod.md §6): body, legs with "
                                  "three revolute joints, link and point masses, gears and rotors, servo "
                                  "stiffness and motor damping, force-sensor elasticity and damping τ. "
                                  "Build one with msu_hexapod().")
      .def_property_readonly("body_mass", [](const wh::PhysicalHexapod& h) { return h.body.mass; },
                             "Body mass [kg].")
      .def_property_readonly("body_com", [](const wh::PhysicalHexapod& h) { return Eigen::Vector3d(h.body.com); },
                             "Body centre of mass, body frame (3,) [m].")
      .def_property_readonly("body_inertia", [](const wh::PhysicalHexapod& h) { return Eigen::Matrix3d(h.body.inertia); },
                             "Body inertia tensor about the centre of mass (3x3) [kg m^2].")
      .def_readonly("legs", &wh::PhysicalHexapod::legs, "The PhysicalLeg list (6 for the MSU machine).")
      .def_property_readonly("sensor", [](const wh::PhysicalHexapod& h) {
        return h.sensor.model == wh::SensorModel::ShankDiagonal ? "shank" : "joints";
      }, "Sensor stiffness model (§6.4): 'shank' (diagonal in the shank frame) or 'joints'.")
      .def_property_readonly("sensor_c_axial", [](const wh::PhysicalHexapod& h) { return h.sensor.c_axial; },
                             "Axial sensor stiffness c_a [N/m] ('shank' model).")
      .def_property_readonly("sensor_c_lateral", [](const wh::PhysicalHexapod& h) { return h.sensor.c_lateral; },
                             "Lateral sensor stiffness c_l [N/m] ('shank' model).")
      .def_property_readonly("sensor_joint_stiffness", [](const wh::PhysicalHexapod& h) { return h.sensor.joint_stiffness; },
                             "Joint compliance stiffness kappa [N m/rad] ('joints' model).")
      .def_property_readonly("sensor_tau", [](const wh::PhysicalHexapod& h) { return h.sensor.tau; },
                             "Sensor damping time constant tau [s]: B_i = tau C_i.")
      .def_property_readonly("knee", [](const wh::PhysicalHexapod& h) { return knee_name(h.knee); },
                             "Knee branch of the inverse kinematics (§6.2): 'up' or 'down'.")
      .def_readonly("length_unit", &wh::PhysicalHexapod::length_unit,
                    "The length unit ell of (2.12) [m].")
      .def_readonly("tripod", &wh::PhysicalHexapod::tripod, "0-based indices of the tripod stance legs.")
      .def(py::pickle(  // plain data; validated again on load
          [](const wh::PhysicalHexapod& h) {
            py::list legs;
            for (const auto& l : h.legs) legs.append(leg_state(l));
            return py::make_tuple(h.body.mass, Eigen::Vector3d(h.body.com), Eigen::Matrix3d(h.body.inertia), legs,
                                  static_cast<int>(h.sensor.model), h.sensor.c_axial, h.sensor.c_lateral,
                                  h.sensor.joint_stiffness, h.sensor.tau, static_cast<int>(h.knee), h.length_unit,
                                  h.tripod);
          },
          [](const py::tuple& t) {
            require<DimensionError>(t.size() == 12, "PhysicalHexapod: bad pickle state (", t.size(), " fields)");
            wh::PhysicalHexapod h;
            h.body.mass = t[0].cast<double>();
            h.body.com = t[1].cast<Eigen::Vector3d>();
            h.body.inertia = t[2].cast<Eigen::Matrix3d>();
            for (auto item : t[3].cast<py::list>()) h.legs.push_back(leg_from_state(item.cast<py::tuple>()));
            h.sensor.model = t[4].cast<int>() == static_cast<int>(wh::SensorModel::ShankDiagonal)
                                 ? wh::SensorModel::ShankDiagonal
                                 : wh::SensorModel::JointCompliance;
            h.sensor.c_axial = t[5].cast<double>();
            h.sensor.c_lateral = t[6].cast<double>();
            h.sensor.joint_stiffness = t[7].cast<double>();
            h.sensor.tau = t[8].cast<double>();
            h.knee = t[9].cast<int>() == static_cast<int>(wh::KneeBranch::Up) ? wh::KneeBranch::Up : wh::KneeBranch::Down;
            h.length_unit = t[10].cast<double>();
            h.tripod = t[11].cast<std::vector<int>>();
            wh::validate(h);
            return h;
          }))
      .def("__repr__", [](const wh::PhysicalHexapod& h) {
        std::string tri;
        for (int i : h.tripod) tri += (tri.empty() ? "" : ", ") + std::to_string(i);
        return "PhysicalHexapod(legs=" + std::to_string(h.legs.size()) + ", body_mass=" + repr_num(h.body.mass) +
               ", knee='" + knee_name(h.knee) + "', sensor='" +
               (h.sensor.model == wh::SensorModel::ShankDiagonal ? "shank" : "joints") +
               "', sensor_tau=" + repr_num(h.sensor.tau) + ", length_unit=" + repr_num(h.length_unit) +
               ", tripod=[" + tri + "])";
      });

  m.def(
      "msu_hexapod",
      [](double tau, const std::string& knee, const std::string& sensor, double axial_ratio, double joint_stiffness,
         py::handle tripod, double l0_elevation, py::handle length_unit) {
        constexpr const char* w = "msu_hexapod";
        wh::MsuOptions o;
        o.tau = tau;
        o.knee = knee_branch(knee, w);
        o.sensor = sensor_model(sensor, w);
        o.axial_ratio = axial_ratio;
        o.joint_stiffness = joint_stiffness;
        if (!tripod.is_none()) o.tripod = leg_list(tripod, w, "tripod");
        o.l0_elevation = l0_elevation;
        if (!length_unit.is_none()) o.length_unit = cast_arg<double>(length_unit, w, "length_unit", "a number [m] or None");
        return wh::msu_hexapod(o);
      },
      py::kw_only(), py::arg("tau") = 0.6, py::arg("knee") = "up", py::arg("sensor") = "shank",
      py::arg("axial_ratio") = 1.0, py::arg("joint_stiffness") = 1e3, py::arg("tripod") = py::none(),
      py::arg("l0_elevation") = 0.0, py::arg("length_unit") = py::none(),
      "The section-5 machine of the paper (parameter table hexapod.md §7) with every modelling choice of "
      "§6.6 a parameter: tau (B_i = tau C_i, printed 0.6 s), the knee branch, the sensor model ('shank': "
      "c_a e e' + c_l (E - e e') with c_a c_l = 25e8 and c_a/c_l = axial_ratio; 'joints': J_f^-T diag(kappa) "
      "J_f^-1), the tripod (0-based legs, default (0, 3, 4)), the elevation of link l0, the length unit of "
      "(2.12) (default l_d = l0 + l1 + a/2).\n\n"
      "tau [s]; knee: 'up' or 'down'; sensor: 'shank' or 'joints'; axial_ratio: c_a/c_l; joint_stiffness: "
      "kappa [N m/rad] of the 'joints' model; tripod: 0-based leg indices; l0_elevation [rad]; length_unit [m] "
      "(None: l_d). Returns a PhysicalHexapod.");

  m.def(
      "leg_stance",
      [](const wh::PhysicalHexapod& h, int leg, double reach, double depth, py::handle knee) {
        constexpr const char* w = "leg_stance";
        require(leg >= 0 && leg < static_cast<int>(h.legs.size()), arg_context(w, "leg"), "must be in 0 .. ",
                h.legs.size() - 1, ", got ", leg);
        const wh::KneeBranch k = knee.is_none() ? h.knee : knee_branch(cast_arg<std::string>(knee, w, "knee", "'up', 'down' or None"), w);
        return stance_dict(wh::leg_stance(h.legs[static_cast<std::size_t>(leg)], reach, depth, k, {}, leg));
      },
      py::arg("machine"), py::arg("leg"), py::arg("reach"), py::arg("depth"), py::arg("knee") = py::none(),
      "Inverse kinematics of one leg (§6.2) for the foot at reach ρ and depth h in the leg plane: joints, "
      "angles, the foot Jacobian J_f and the distances to the singular sets.\n\n"
      "machine: PhysicalHexapod; leg: 0-based leg index; reach, depth [m]; knee: 'up', 'down' or None (the "
      "machine's branch). Returns a dict (reach, depth, foot, p1, p2, p3, theta, Jf, s, d_axis, d_out, d_in).");

  m.def(
      "build_model",
      [](const wh::PhysicalHexapod& h, double reach, double depth, py::handle stance_legs) {
        std::vector<int> legs = leg_list(stance_legs, "build_model", "stance_legs");
        if (legs.empty()) legs = wh::all_legs(h);
        wh::BuiltModel b = [&] {
          py::gil_scoped_release release;
          return wh::build_model(h, reach, depth, legs);
        }();
        py::dict d;
        d["model"] = b.model;
        d["A"] = Eigen::Matrix<double, 6, 6>(b.A);
        d["stance_legs"] = b.stance_legs;
        py::list st;
        for (const auto& s : b.stances) st.append(stance_dict(s));
        d["stances"] = st;
        d["d_axis"] = b.d_axis;
        d["d_out"] = b.d_out;
        d["d_in"] = b.d_in;
        return d;
      },
      py::arg("machine"), py::arg("reach"), py::arg("depth"), py::arg("stance_legs") = py::none(),
      "The small-motion model (1.6) of the machine with every leg at (reach, depth) (left/right mirror "
      "images) and the given stance legs (default: all; swing legs rigid with the body): a dict with "
      "'model' (SmallMotionModel), 'A', 'stances' (per machine leg), 'd_axis', 'd_out', 'd_in' (minima).\n\n"
      "machine: PhysicalHexapod; reach, depth [m] (§6.2); stance_legs: 0-based indices of the legs on the "
      "ground (None: all). The matrices follow §6.3-§6.4.");

  py::class_<wh::StabilityMap> map_cls(m, "StabilityMap",
                               "A stability map over reach × depth: per-gain arrays of shape (gains, depth, "
                               "reach), NaN outside the workspace; distances in units of l2.");
  map_cls.def_property_readonly("reach", [](const wh::StabilityMap& s) { return Eigen::VectorXd(s.reach); },
                             "Reach axis of the grid [m].")
      .def_property_readonly("depth", [](const wh::StabilityMap& s) { return Eigen::VectorXd(s.depth); },
                             "Depth axis of the grid [m].")
      .def_readonly("gains", &wh::StabilityMap::gains, "The force-feedback gains k (dimensionless).")
      .def_readonly("length_unit", &wh::StabilityMap::length_unit, "The length unit ell used by (2.12) [m].")
      .def_readonly("l2", &wh::StabilityMap::l2, "The unit of the distances d_axis, d_out, d_in [m].")
      .def_property_readonly("workspace", [](const wh::StabilityMap& s) { return Eigen::MatrixXi(s.workspace); },
                             "(depth, reach): 1 where the stance was built (inside the workspace).")
      .def_property_readonly("d_axis", [](const wh::StabilityMap& s) { return Eigen::MatrixXd(s.d_axis); },
                             "(depth, reach): distance of the foot to the joint-1 axis / l2 (minimum over legs).")
      .def_property_readonly("d_out", [](const wh::StabilityMap& s) { return Eigen::MatrixXd(s.d_out); },
                             "(depth, reach): (l1 + l2 - s) / l2, the distance to the stretched knee (minimum over legs).")
      ;
  map_cls.def_property_readonly("d_in", [](const wh::StabilityMap& s) { return Eigen::MatrixXd(s.d_in); },
                             "(depth, reach): (s - |l1 - l2|) / l2, the distance to the folded knee (minimum over legs).");
  for (const MapArray& a : kMapArrays)  // the per-gain arrays (AttributeError when not computed)
    map_cls.def_property_readonly(a.name, [a](const wh::StabilityMap& s) { return map_array(s, a); }, a.doc);
  map_cls
      .def_property_readonly("outputs", [](const wh::StabilityMap& s) {
        py::list names;
        for (const MapArray& a : kMapArrays)
          if (s.outputs.*(a.flag)) names.append(a.name);
        return py::tuple(names);
      }, "The names of the per-gain arrays computed (stability_map's outputs); the others raise AttributeError.")
      .def_readonly("failed_points", &wh::StabilityMap::failed_points,
                    "Grid points inside the workspace where an analysis failed (their entries are NaN).")
      .def("__repr__", [](const wh::StabilityMap& s) {
        Eigen::Index inside = 0;
        for (Eigen::Index i = 0; i < s.workspace.size(); ++i) inside += s.workspace.data()[i] != 0;
        return "StabilityMap(reach=" + repr_array(s.reach) + ", depth=" + repr_array(s.depth) +
               ", gains=" + repr_array(s.gains) + ", workspace_points=" + std::to_string(inside) +
               ", failed_points=" + std::to_string(s.failed_points) + ", length_unit=" +
               repr_num(s.length_unit) + ", l2=" + repr_num(s.l2) + ")";
      });

  m.def(
      "stability_map",
      [](const wh::PhysicalHexapod& h, py::handle reach, py::handle depth, py::handle gains,
         py::handle stance_legs, int threads, py::handle length_unit, py::handle outputs, py::object progress) {
        constexpr const char* w = "stability_map";
        wh::StabilityMapOptions o;
        o.outputs = map_outputs(outputs, w);
        as_sequence(gains, w, "gains", "gains k");  // a list, tuple or 1-d array (not a 0-d array)
        const Eigen::VectorXd g = as_vector(gains, w, "gains");
        o.gains.assign(g.data(), g.data() + g.size());
        o.stance_legs = leg_list(stance_legs, w, "stance_legs");
        o.threads = threads;
        if (!length_unit.is_none()) o.length_unit = cast_arg<double>(length_unit, w, "length_unit", "a number [m] or None");
        if (!progress.is_none()) {
          o.progress = [progress](std::size_t done, std::size_t total) {
            py::gil_scoped_acquire acquire;
            progress(done, total);
            if (PyErr_CheckSignals() != 0) throw py::error_already_set();
          };
        }
        const Eigen::VectorXd r = as_vector(reach, w, "reach"), d = as_vector(depth, w, "depth");
        py::gil_scoped_release release;
        return wh::stability_map(h, r, d, o);
      },
      py::arg("machine"), py::arg("reach"), py::arg("depth"), py::kw_only(), py::arg_v("gains", py::make_tuple(40.0), "(40.0,)"),
      py::arg("stance_legs") = py::none(), py::arg("threads") = 0, py::arg("length_unit") = py::none(),
      py::arg("outputs") = py::none(), py::arg("progress") = py::none(),
      "Stability map (§6.5) over the grid reach × depth for each gain: the full system's stability "
      "degree, the reduced fast/slow degrees, the Metelitsyn margins (2.7), (2.12) (matrix and scalar "
      "forms, and the exact per-eigenvector tests), λmin sym(A_q + k A_F), the distances to the singular "
      "sets. Runs in C++ threads with the GIL released; progress(done, total) is called from the calling "
      "thread (Ctrl-C cancels).\n\n"
      "machine: PhysicalHexapod; reach, depth: 1-D grid axes [m]; gains: the gains k; stance_legs: 0-based "
      "legs on the ground (None: all); threads: worker threads (0: all cores); length_unit: ell of (2.12) [m] "
      "(None: the machine's); outputs: the names of the arrays to compute (None: all of stability_degree, "
      "fast_degree, slow_degree, fast_rho, fast_rho_scalar, slow_rho, slow_rho_scalar, fast_exact, slow_exact, "
      "Ps_min_eig), e.g. ['stability_degree'] alone solves one eigenvalues-only QEP per point and gain. "
      "Returns a StabilityMap (its outputs attribute lists what was computed).");
}

}  // namespace walker::bindings
