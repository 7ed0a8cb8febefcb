#include "core/Simulation.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"
#include "core/Substructure.h"

namespace legsim {

int Model::findBody(const std::string& body) const {
  for (size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == body) return static_cast<int>(i);
  return -2;
}

std::unique_ptr<RigidSystem> makeInitialSystem(const Model& model) {
  auto sys = std::make_unique<RigidSystem>(model.gravity);
  try {
    for (const BodySpec& b : model.bodies) {
      int i = sys->addBody(b.name, b.inertia, b.p_WB, b.R_WB);
      sys->setVelocity(i, b.v_WCom, b.w_WB);
      if (b.kinematic) sys->setKinematic(i, true);
      if (!b.gravity) sys->setGravity(i, false);
      if (b.logForces) sys->logAppliedForces(i);
    }
  } catch (const NonFiniteState& e) {
    throw DivergenceError(0.0, std::string(e.what()) + " in the initial state");
  }
  return sys;
}

namespace {

// Largest force (N) or torque (N*m) handed to ODE on one body: 1e12 [U: eight orders of magnitude
// above the largest load of the sources (tens of kN), and small enough that one step of any body
// cannot overflow a double; a larger one is a diverged element, not physics].
constexpr double kMaxBodyLoad = 1e12;

bool loadOk(const dReal* a) {
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(a[i]) <= kMaxBodyLoad)) return false;  // false for NaN
  return true;
}

// The first body whose accumulated force or torque is NaN, infinite or beyond kMaxBodyLoad; -1.
int bodyWithBadLoad(const RigidSystem& sys) {
  for (int b = 0; b < sys.bodyCount(); ++b)
    if (!loadOk(dBodyGetForce(sys.odeBody(b))) || !loadOk(dBodyGetTorque(sys.odeBody(b)))) return b;
  return -1;
}

void clearBodyLoads(const RigidSystem& sys) {
  for (int b = 0; b < sys.bodyCount(); ++b) {
    dBodySetForce(sys.odeBody(b), 0, 0, 0);
    dBodySetTorque(sys.odeBody(b), 0, 0, 0);
  }
}

// Which body's state ODE's step left NaN or infinite, and what of it.
std::string nonFiniteBody(const RigidSystem& sys) {
  for (int b = 0; b < sys.bodyCount(); ++b) {
    const char* what = !sys.comPosition(b).allFinite()       ? "position"
                       : !sys.R_WB(b).allFinite()            ? "orientation"
                       : !sys.comVelocity(b).allFinite()     ? "velocity"
                       : !sys.angularVelocity(b).allFinite() ? "angular velocity"
                                                             : nullptr;
    if (what) return "body " + sys.bodyName(b) + ": its " + what + " became NaN or infinite";
  }
  return "a body state became NaN or infinite";
}

}  // namespace

Simulation::Simulation(const Model& model) : model_(model), sys_(makeInitialSystem(model)) {
  // Hard joints (rig fixtures, glue) are stiff: small CFM and ODE's usual ERP of 0.2.
  dWorldSetERP(sys_->world(), 0.2);
  dWorldSetCFM(sys_->world(), 1e-10);
  v0_.resize(sys_->bodyCount());
  w0_.resize(sys_->bodyCount());
  for (size_t i = 0; i < model_.elements.size(); ++i)
    if (dynamic_cast<const Substructure*>(model_.elements[i].get()))
      substructures_.push_back(static_cast<int>(i));
  supersededBy_.assign(model_.elements.size(), -1);
  for (int i : substructures_)
    for (int e : substructure(i).supersededElements()) {
      LEGSIM_ASSERT(e >= 0 && e < static_cast<int>(model_.elements.size()) && supersededBy_[e] < 0,
                    "an element superseded by one substructure at most");
      supersededBy_[e] = i;
    }
  applyOrder_ = substructures_;
  for (size_t i = 0; i < model_.elements.size(); ++i)
    if (std::find(substructures_.begin(), substructures_.end(), static_cast<int>(i)) ==
        substructures_.end())
      applyOrder_.push_back(static_cast<int>(i));
  int total = 0;
  for (const auto& e : model_.elements) {
    historyOffset_.push_back(total);
    total += e->historySize();
  }
  history_.assign(total, 0.0);
  for (size_t i = 0; i < model_.elements.size(); ++i)
    model_.elements[i]->initHistory(*sys_, history_.data() + historyOffset_[i]);
  createContinuousState();
  createFixtures();
  contactGroup_.reset(dJointGroupCreate(0));
  contactForce_.assign(model_.frictionContacts.size(), 0.0);

  // Channels: elements, probes, friction contacts, energy.
  std::vector<ChannelSpec> specs;
  for (const auto& e : model_.elements) {
    channelOffset_.push_back(static_cast<int>(specs.size()));
    e->listChannels(specs);
  }
  for (const auto& p : model_.probes) {
    channelOffset_.push_back(static_cast<int>(specs.size()));
    p->listChannels(specs);
  }
  // Rig fixtures report the force they hold their body with (glue joints are load cells instead).
  for (size_t i = 0; i < model_.fixtures.size(); ++i)
    if (model_.fixtures[i].kind != FixtureSpec::Kind::Glue) {
      reactionFixtures_.push_back(static_cast<int>(i));
      if (model_.fixtures[i].kind == FixtureSpec::Kind::NoRotation)
        specs.push_back({model_.fixtures[i].name + ".reaction_torque", "N*m"});
      else
        specs.push_back({model_.fixtures[i].name + ".reaction_force", "N"});
    }
  for (const auto& c : model_.frictionContacts) specs.push_back({c.name + ".normal_force", "N"});
  const size_t beforeFractures = specs.size();
  GlueFractures::listChannels(model_, specs);
  fractureChannels_ = static_cast<int>(specs.size() - beforeFractures);
  specs.push_back({"energy.kinetic", "J"});
  specs.push_back({"energy.stored", "J"});
  specs.push_back({"energy.dissipated", "J"});
  specs.push_back({"energy.balance_error", "J"});
  recorder_.add(specs);
  fractures_ = std::make_unique<GlueFractures>(model_, recorder_);
  window_ = std::make_unique<EvaluationWindow>(model_.window, recorder_);
  for (const auto& rule : model_.releases) {
    int c = recorder_.find(rule.channel);
    LEGSIM_ASSERT(c >= 0, "release rule: no channel " + rule.channel);
    releaseChannel_.push_back(c);
    releasePeak_.emplace_back(rule.threshold, rule.fraction);
  }
  for (int i : substructures_) {
    superseded_.emplace_back();
    for (const auto& name :
         static_cast<const Substructure&>(*model_.elements[i]).supersededChannels()) {
      int c = recorder_.find(name);
      LEGSIM_ASSERT(c >= 0, "substructure supersedes an unknown channel " + name);
      superseded_.back().push_back(c);
    }
    supersedeScratch_.resize(std::max(supersedeScratch_.size(), superseded_.back().size()));
  }

  // Initial energy: nothing dissipated, no work done yet.
  std::vector<double> copy = history_;
  double stored = 0.0, dissipatedBefore = 0.0;
  {
    // Evaluate stored energy without applying forces to the bodies: apply, then clear the forces.
    const EnergyReport atStart = applyElements(copy);
    stored = atStart.stored;
    // What the history says was lost before t = 0 (a seat foam that starts compressed on its
    // loading curve) is part of the constant, not a loss of the run.
    dissipatedBefore = atStart.dissipatedState;
    for (int b = 0; b < sys_->bodyCount(); ++b) {
      dBodySetForce(sys_->odeBody(b), 0, 0, 0);
      dBodySetTorque(sys_->odeBody(b), 0, 0, 0);
    }
  }
  energy_.kinetic = sys_->kineticEnergy();
  energy_.gravity = sys_->gravityPotential();
  energy_.stored = stored;
  energy_.initial = energy_.kinetic + energy_.gravity + stored + dissipatedBefore;
  energyScale_ = energy_.kinetic + stored + 1.0;
  // The t = 0 row shows the initial state: element channels from that evaluation's history.
  std::swap(history_, copy);
  sampleChannels();
  std::swap(history_, copy);
}

Simulation::~Simulation() {
  for (dJointID j : fixtureJoints_) dJointDestroy(j);
}

void Simulation::createFixtures() {
  fixtureFeedback_.assign(model_.fixtures.size(), dJointFeedback{});
  dWorldID w = sys_->world();
  for (size_t i = 0; i < model_.fixtures.size(); ++i) {
    const FixtureSpec& f = model_.fixtures[i];
    dBodyID a = sys_->odeBody(f.body), b = sys_->odeBody(f.other);
    dJointID j = nullptr;
    switch (f.kind) {
      case FixtureSpec::Kind::Clamp:
      case FixtureSpec::Kind::Glue:
        j = dJointCreateFixed(w, nullptr);
        dJointAttach(j, a, b);
        dJointSetFixed(j);
        break;
      case FixtureSpec::Kind::Pin:
        j = dJointCreateBall(w, nullptr);
        dJointAttach(j, a, b);
        dJointSetBallAnchor(j, f.p_W.x(), f.p_W.y(), f.p_W.z());
        break;
      case FixtureSpec::Kind::Slider:
        j = dJointCreateSlider(w, nullptr);
        dJointAttach(j, a, b);
        dJointSetSliderAxis(j, f.axis_W.x(), f.axis_W.y(), f.axis_W.z());
        break;
      case FixtureSpec::Kind::Hinge:
        j = dJointCreateHinge(w, nullptr);
        dJointAttach(j, a, b);
        dJointSetHingeAnchor(j, f.p_W.x(), f.p_W.y(), f.p_W.z());
        dJointSetHingeAxis(j, f.axis_W.x(), f.axis_W.y(), f.axis_W.z());
        break;
      case FixtureSpec::Kind::NoRotation:
        // An angular motor about the three world axes holding the angular velocity at zero: the
        // body translates freely but keeps its orientation (e.g. a pelvis held level by the inertia
        // of the upper body that the model leaves out).
        j = dJointCreateAMotor(w, nullptr);
        dJointAttach(j, a, b);
        dJointSetAMotorMode(j, dAMotorUser);
        dJointSetAMotorNumAxes(j, 3);
        for (int k = 0; k < 3; ++k) {
          dJointSetAMotorAxis(j, k, 0, k == 0, k == 1, k == 2);
          dJointSetAMotorParam(j, dParamVel + dParamGroup * k, 0.0);
          dJointSetAMotorParam(j, dParamFMax + dParamGroup * k, 1e6);  // N*m, never reached
        }
        break;
    }
    dJointSetFeedback(j, &fixtureFeedback_[i]);
    fixtureJoints_.push_back(j);
  }
}

void Simulation::createContactJoints() {
  dJointGroupEmpty(contactGroup_.get());
  contactJoints_.clear();
  contactFeedback_.clear();
  contactPair_.clear();
  contactNormal_.clear();
  constexpr int kMax = 4;
  ContactPoint points[kMax];
  // Reserve so feedback addresses stay valid while ODE writes them.
  contactFeedback_.reserve(kMax * model_.frictionContacts.size());
  for (size_t i = 0; i < model_.frictionContacts.size(); ++i) {
    const FrictionContactPair& pair = model_.frictionContacts[i];
    int n = collideShapes(*sys_, pair.a, pair.b, points, kMax);
    double erp = 0.0, cfm = 0.0;
    softContactParameters(pair.stiffness, pair.damping, model_.timeStep, erp, cfm);
    for (int k = 0; k < n; ++k) {
      dContact c{};
      c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      c.surface.mu = pair.friction;
      c.surface.soft_erp = erp;
      c.surface.soft_cfm = cfm;
      // ODE's normal points into body 1 (shape a); FCL's points from a to b.
      Vec3 n_W = -points[k].n_W;
      for (int d = 0; d < 3; ++d) {
        c.geom.pos[d] = points[k].p_W[d];
        c.geom.normal[d] = n_W[d];
      }
      c.geom.depth = points[k].depth;
      dJointID j = dJointCreateContact(sys_->world(), contactGroup_.get(), &c);
      dJointAttach(j, sys_->odeBody(pair.a.body), sys_->odeBody(pair.b.body));
      contactFeedback_.push_back({});
      dJointSetFeedback(j, &contactFeedback_.back());
      contactJoints_.push_back(j);
      contactPair_.push_back(static_cast<int>(i));
      contactNormal_.push_back(n_W);
    }
  }
}

StepContext Simulation::context(size_t element) const {
  const double* y = continuous_->size() > 0 ? continuous_->data() + stateOffset_[element] : nullptr;
  return {time_, model_.timeStep, y};
}

void Simulation::createContinuousState() {
  std::vector<double> y0;
  bool multirate = false;
  for (size_t i = 0; i < model_.elements.size(); ++i) {
    stateOffset_.push_back(static_cast<int>(y0.size()));
    y0.resize(y0.size() + model_.elements[i]->stateSize(), 0.0);
    model_.elements[i]->initState(*sys_, history_.data() + historyOffset_[i],
                                  y0.data() + stateOffset_[i]);
    multirate = multirate || model_.elements[i]->hasFastState();
  }
  // y' of the elements whose fast flag equals `fast`; zero on the others' entries.
  auto rhs = [this](bool fast) {
    return [this, fast](double t, const double* y, double* ydot) {
      for (size_t i = 0; i < model_.elements.size(); ++i) {
        const ForceElement& e = *model_.elements[i];
        if (e.stateSize() == 0) continue;
        if (e.hasFastState() == fast)
          e.stateDerivative(t, y + stateOffset_[i], history_.data() + historyOffset_[i],
                            ydot + stateOffset_[i]);
        else
          std::fill_n(ydot + stateOffset_[i], e.stateSize(), 0.0);
      }
    };
  };
  if (!multirate) {
    continuous_ = std::make_unique<ContinuousState>(std::move(y0), rhs(false));
    return;
  }
  auto evolve = [this](double t0, double t1, double* y) {
    for (size_t i = 0; i < model_.elements.size(); ++i)
      if (model_.elements[i]->hasFastState())
        model_.elements[i]->evolveFast(t0, t1, y + stateOffset_[i],
                                       history_.data() + historyOffset_[i], *sys_);
  };
  continuous_ = std::make_unique<ContinuousState>(std::move(y0), rhs(false), rhs(true), evolve,
                                                  model_.timeStep);
}

EnergyReport Simulation::applyElements(std::vector<double>& history) {
  EnergyReport sum;
  for (int i : applyOrder_) {
    int owner = supersededBy_[i];
    if (owner >= 0 && substructure(owner).isActive(history.data() + historyOffset_[owner]))
      continue;  // the substructure applies its forces and reports its energy
    EnergyReport r =
        model_.elements[i]->apply(*sys_, history.data() + historyOffset_[i], context(i));
    if (!std::isfinite(r.stored + r.dissipatedState + r.dissipationPower + r.inputPower))
      throw DivergenceError(time_, "element " + model_.elements[i]->name() +
                                       ": its energy or power became NaN or infinite");
    sum.stored += r.stored;
    sum.dissipatedState += r.dissipatedState;
    sum.dissipationPower += r.dissipationPower;
    sum.inputPower += r.inputPower;
  }
  // The broken bones' hinges, releasing their moment (ADR 0025).
  const EnergyReport hinges = fractures_->apply(*sys_);
  sum.stored += hinges.stored;
  sum.dissipatedState += hinges.dissipatedState;
  // Before the loads reach ODE (and before the prescribed bodies' are cleared): one pass over the
  // bodies; only a bad load pays for finding the element behind it.
  if (int b = bodyWithBadLoad(*sys_); b >= 0) reportBadLoad(b, history);
  sum.inputPower += prescribedBodyPower();
  return sum;
}

void Simulation::reportBadLoad(int body, std::vector<double> history) {
  // The elements again on a copy of the history, one at a time from cleared accumulators, at the
  // same body state: the first after which the body's load is bad produced it.
  clearBodyLoads(*sys_);
  std::string culprit = "the force elements together";
  for (int i : applyOrder_) {
    int owner = supersededBy_[i];
    if (owner >= 0 && substructure(owner).isActive(history.data() + historyOffset_[owner]))
      continue;
    model_.elements[i]->apply(*sys_, history.data() + historyOffset_[i], context(i));
    if (bodyWithBadLoad(*sys_) >= 0) {
      culprit = "element " + model_.elements[i]->name();
      break;
    }
  }
  throw DivergenceError(time_, culprit + " put a NaN, infinite or larger than 1e12 N (N*m) " +
                                   "force or torque on body " + sys_->bodyName(body));
}

void Simulation::step() {
  try {
    advance();
  } catch (const NonFiniteState& e) {  // a pose or velocity set by an element or substructure
    throw DivergenceError(time_, e.what());
  }
}

void Simulation::advance() {
  const double h = model_.timeStep;
  switchSubstructures();
  createContactJoints();
  sys_->beginForceLog(h);  // virtual load cells inside bodies read the forces of this step
  closeEnergyBalance(applyElements(history_));
  for (int b = 0; b < sys_->bodyCount(); ++b)
    v0_[b] = sys_->comVelocity(b), w0_[b] = sys_->angularVelocity(b);
  dWorldStep(sys_->world(), h);
  continuous_->advance(time_ + h);  // with the history of this step's force evaluation
  time_ += h;
  ++steps_;
  if (!sys_->finite()) throw DivergenceError(time_, nonFiniteBody(*sys_));
  accountConstraintWork();
  endSubstructureSteps();
  fractures_->advanceHinges(time_, *sys_, fixtureFeedback_);
  sampleChannels();
  supersedeChannels();
  fractures_->update(time_, *sys_, fixtureJoints_, fixtureFeedback_, recorder_.values());
  recorder_.updatePeaks(time_);
  if (window_->update(time_, h, recorder_.currentValues())) recorder_.closeWindow(time_);
  applyReleases();
}

void Simulation::refixGlue(const std::vector<int>& bodies) {
  for (size_t k = 0; k < model_.fixtures.size(); ++k) {
    const FixtureSpec& f = model_.fixtures[k];
    bool fixed = f.kind == FixtureSpec::Kind::Glue || f.kind == FixtureSpec::Kind::Clamp;
    bool touches = std::find(bodies.begin(), bodies.end(), f.body) != bodies.end() ||
                   std::find(bodies.begin(), bodies.end(), f.other) != bodies.end();
    // A broken glue is a ball joint now (GlueFractures): nothing to fix again.
    if (fixed && touches && dJointIsEnabled(fixtureJoints_[k]) &&
        dJointGetType(fixtureJoints_[k]) == dJointTypeFixed)
      dJointSetFixed(fixtureJoints_[k]);
  }
}

const Substructure& Simulation::substructure(int element) const {
  return static_cast<const Substructure&>(*model_.elements[element]);
}

void Simulation::switchSubstructures() {
  // Switch-outs first and last in, first out: nested windows (knee fibres around a tibia shaft
  // whose epiphysis they are tied to) close inside out.
  for (auto it = substructures_.rbegin(); it != substructures_.rend(); ++it) {
    const double* hist = history_.data() + historyOffset_[*it];
    const Substructure& s = substructure(*it);
    if (s.isActive(hist) && s.wantsSwitchOut(time_, *sys_, hist)) switchOut(*it);
  }
  for (int i : substructures_) {
    const double* hist = history_.data() + historyOffset_[i];
    const Substructure& s = substructure(i);
    if (!s.isActive(hist) && s.wantsSwitchIn(time_, *sys_, hist)) switchIn(i);
  }
}

void Simulation::placeShadows() {
  // ODE moved the shadows on their start velocities over the last step; their holders have them
  // elsewhere.
  for (int i : substructures_) {
    const double* hist = history_.data() + historyOffset_[i];
    const Substructure& s = substructure(i);
    if (s.isActive(hist)) s.placeShadows(*sys_, hist, continuous_->data() + stateOffset_[i]);
  }
}

void Simulation::exchangeMass(int i, bool in) {
  // The other active substructures hold the inertia of the bodies they move.
  std::vector<BodyMassLender::Holder> holders;
  for (int k : substructures_) {
    double* hist = history_.data() + historyOffset_[k];
    if (k != i && substructure(k).isActive(hist))
      holders.push_back({&substructure(k), hist, continuous_->data() + stateOffset_[k]});
  }
  BodyMassLender lender(*sys_, std::move(holders));
  substructure(i).exchangeMass(in, *sys_, lender, history_.data() + historyOffset_[i],
                               continuous_->data() + stateOffset_[i]);
  refixGlue(lender.changedRigidBodies());
}

void Simulation::switchIn(int i) {
  const Substructure& s = substructure(i);
  double* hist = history_.data() + historyOffset_[i];
  placeShadows();
  std::vector<int> superseded = s.supersededElements();
  for (size_t k = 0; k < superseded.size(); ++k)
    s.takeOver(k, history_.data() + historyOffset_[superseded[k]], hist);
  double* y = continuous_->data() + stateOffset_[i];
  s.switchIn(time_, *sys_, hist, y);
  exchangeMass(i, true);
  for (int k : s.releasedFixtures()) dJointDisable(fixtureJoints_[k]);
  for (int b : s.replacedBodies()) sys_->setKinematic(b, true), sys_->setCaptured(b, true);
  continuous_->reset();
}

void Simulation::switchOut(int i) {
  const Substructure& s = substructure(i);
  double* hist = history_.data() + historyOffset_[i];
  const std::vector<int>& bodies = s.replacedBodies();
  placeShadows();
  std::vector<RigidBodyState> r =
      s.switchOut(time_, *sys_, hist, continuous_->data() + stateOffset_[i]);
  for (size_t k = 0; k < bodies.size(); ++k) {
    sys_->setCaptured(bodies[k], false);
    sys_->setKinematic(bodies[k], false);
    sys_->setPose(bodies[k], r[k].p_WB, r[k].R_WB);
    sys_->setVelocity(bodies[k], r[k].v_WCom, r[k].w_WB);
  }
  for (int k : s.releasedFixtures()) {
    dJointEnable(fixtureJoints_[k]);
    // Glued again where the pieces are now; a rig slider the element held keeps its axis and
    // the piece its orientation.
    if (model_.fixtures[k].kind == FixtureSpec::Kind::Glue) dJointSetFixed(fixtureJoints_[k]);
  }
  exchangeMass(i, false);
  std::vector<int> superseded = s.supersededElements();
  for (size_t k = 0; k < superseded.size(); ++k)
    s.handBack(k, hist, history_.data() + historyOffset_[superseded[k]]);
  continuous_->reset();
}

void Simulation::endSubstructureSteps() {
  for (int i : substructures_) {
    const auto& s = static_cast<const Substructure&>(*model_.elements[i]);
    double* hist = history_.data() + historyOffset_[i];
    if (!s.isActive(hist)) continue;
    s.endStep(continuous_->data() + stateOffset_[i], hist);
    const auto& fixtures = s.releasedFixtures();
    for (size_t k = 0; k < fixtures.size(); ++k)
      s.fixtureWrench(static_cast<int>(k), *sys_, hist, fixtureFeedback_[fixtures[k]]);
  }
}

void Simulation::supersedeChannels() {
  for (size_t k = 0; k < substructures_.size(); ++k) {
    int i = substructures_[k];
    const auto& s = static_cast<const Substructure&>(*model_.elements[i]);
    const double* hist = history_.data() + historyOffset_[i];
    if (superseded_[k].empty() || !s.isActive(hist)) continue;
    s.supersedeChannels(hist, supersedeScratch_.data());
    for (size_t c = 0; c < superseded_[k].size(); ++c)
      recorder_.values()[superseded_[k][c]] = supersedeScratch_[c];
  }
}

void Simulation::applyReleases() {
  for (size_t r = 0; r < model_.releases.size(); ++r) {
    if (!releasePeak_[r].update(recorder_.currentValues()[releaseChannel_[r]])) continue;
    for (int e : model_.releases[r].elements)
      model_.elements[e]->release(history_.data() + historyOffset_[e], time_);
  }
}

void Simulation::closeEnergyAtEnd() {
  // The forces at the end state, evaluated on a copy of the history (no side effects), close the
  // last interval of the balance.
  std::vector<double> copy = history_;
  closeEnergyBalance(applyElements(copy));
  for (int b = 0; b < sys_->bodyCount(); ++b) {
    dBodySetForce(sys_->odeBody(b), 0, 0, 0);
    dBodySetTorque(sys_->odeBody(b), 0, 0, 0);
  }
}

double Simulation::prescribedBodyPower() {
  // A prescribed body does not respond to the forces on it, so the elements' push on it is work
  // that its motion puts into the system: P_in = -(F . v + T . w). ODE does not clear the force
  // accumulators of kinematic bodies, so they are cleared here.
  double p = 0.0;
  for (int b = 0; b < sys_->bodyCount(); ++b) {
    dBodyID id = sys_->odeBody(b);
    if (!dBodyIsKinematic(id)) continue;
    const dReal* f = dBodyGetForce(id);
    const dReal* t = dBodyGetTorque(id);
    p -= Vec3(f[0], f[1], f[2]).dot(sys_->comVelocity(b)) +
         Vec3(t[0], t[1], t[2]).dot(sys_->angularVelocity(b));
    dBodySetForce(id, 0, 0, 0);
    dBodySetTorque(id, 0, 0, 0);
  }
  return p;
}

void Simulation::closeEnergyBalance(const EnergyReport& now) {
  // The balance at the time the forces were just evaluated: kinetic and potential energy of that
  // state, the elements' stored energy in it, and the element powers integrated over the interval
  // that ends here by the trapezoidal rule (second order, like the kinetic energy of ODE's
  // semi-implicit Euler step under a force held over the step).
  const double h = model_.timeStep;
  if (steps_ > 0 && lastClosedStep_ < steps_) {
    energy_.dissipated += 0.5 * (lastPowers_.dissipationPower + now.dissipationPower) * h;
    energy_.inputWork += 0.5 * (lastPowers_.inputPower + now.inputPower) * h;
  }
  lastPowers_ = now;
  lastClosedStep_ = steps_;
  energy_.stored = now.stored;
  energy_.dissipatedState = now.dissipatedState;
  energy_.kinetic = sys_->kineticEnergy();
  energy_.gravity = sys_->gravityPotential();
  double balance = energy_.error();
  closedBalance_ = balance;
  energyScale_ =
      std::max(energyScale_, energy_.kinetic + energy_.stored + std::abs(energy_.inputWork) +
                                 std::abs(energy_.constraintWork) + 1.0);
  if (!std::isfinite(balance)) throw DivergenceError(time_, "energy became NaN");
  if (balance > model_.energyTolerance * energyScale_) reportEnergyGrowth(balance);
}

void Simulation::reportEnergyGrowth(double balance) const {
  // Where the energy is: the body holding the most kinetic energy, and the element with the largest
  // dissipation power and stored energy (evaluated again on a copy of the history; the run stops
  // here, so the forces this adds to the bodies are never integrated).
  int body = 0;
  for (int b = 1; b < sys_->bodyCount(); ++b)
    if (sys_->kineticEnergy(b) > sys_->kineticEnergy(body)) body = b;
  std::vector<double> copy = history_;
  int hot = -1, full = -1;
  double power = 0.0, stored = 0.0;
  for (int i : applyOrder_) {
    const EnergyReport r =
        model_.elements[i]->apply(*sys_, copy.data() + historyOffset_[i], context(i));
    if (r.dissipationPower > power) power = r.dissipationPower, hot = i;
    if (r.stored > stored) stored = r.stored, full = i;
  }
  char text[640];
  std::snprintf(text, sizeof text,
                "energy grew by %.6g J without a source (energy scale %.6g J). Most kinetic "
                "energy: body %s, %.4g J (%.3g m/s, %.3g rad/s); largest dissipation power: %s "
                "(%.4g W); largest stored energy: %s (%.4g J). A smaller step helps only when a "
                "stiff element acts on a light body (stable step about 2 sqrt(m/k)); otherwise the "
                "state or law of the elements named is where the energy came from",
                balance, energyScale_, sys_->bodyName(body).c_str(), sys_->kineticEnergy(body),
                sys_->comVelocity(body).norm(), sys_->angularVelocity(body).norm(),
                hot >= 0 ? model_.elements[hot]->name().c_str() : "none", power,
                full >= 0 ? model_.elements[full]->name().c_str() : "none", stored);
  throw DivergenceError(time_, text);
}

void Simulation::accountConstraintWork() {
  const double h = model_.timeStep;
  // Work of a joint's constraint wrench on the dynamic bodies over the step, with the velocities
  // averaged over the step.
  auto jointWork = [&](dJointID j, const dJointFeedback& fb) {
    double p = 0.0;
    for (int side = 0; side < 2; ++side) {
      dBodyID body = dJointGetBody(j, side);
      if (!body || dBodyIsKinematic(body)) continue;
      int b = RigidSystem::indexOf(body);
      const dReal* f = side == 0 ? fb.f1 : fb.f2;
      const dReal* t = side == 0 ? fb.t1 : fb.t2;
      Vec3 v = 0.5 * (v0_[b] + sys_->comVelocity(b)), w = 0.5 * (w0_[b] + sys_->angularVelocity(b));
      p += Vec3(f[0], f[1], f[2]).dot(v) + Vec3(t[0], t[1], t[2]).dot(w);
    }
    return p * h;
  };
  for (size_t i = 0; i < fixtureJoints_.size(); ++i)
    if (dJointIsEnabled(fixtureJoints_[i]))  // released glue carries the mesh's reaction instead
      energy_.constraintWork += jointWork(fixtureJoints_[i], fixtureFeedback_[i]);
  std::fill(contactForce_.begin(), contactForce_.end(), 0.0);
  for (size_t i = 0; i < contactJoints_.size(); ++i) {
    energy_.constraintWork += jointWork(contactJoints_[i], contactFeedback_[i]);
    const dReal* f = contactFeedback_[i].f1;  // on body a: the normal and friction force
    contactForce_[contactPair_[i]] += Vec3(f[0], f[1], f[2]).dot(contactNormal_[i]);
  }
}

void Simulation::sampleChannels() {
  double* out = recorder_.values();
  size_t c = 0;
  for (size_t i = 0; i < model_.elements.size(); ++i, ++c)
    model_.elements[i]->sampleChannels(history_.data() + historyOffset_[i],
                                       out + channelOffset_[c]);
  for (size_t i = 0; i < model_.probes.size(); ++i, ++c)
    model_.probes[i]->sample(*sys_, fixtureFeedback_, out + channelOffset_[c]);
  int next = recorder_.size() - 4 - fractureChannels_ - static_cast<int>(contactForce_.size()) -
             static_cast<int>(reactionFixtures_.size());
  for (int i : reactionFixtures_) {
    bool torque = model_.fixtures[i].kind == FixtureSpec::Kind::NoRotation;
    const dReal* f = torque ? fixtureFeedback_[i].t1 : fixtureFeedback_[i].f1;
    out[next++] = Vec3(f[0], f[1], f[2]).norm();
  }
  for (double f : contactForce_) out[next++] = f;
  next += fractureChannels_;  // written by GlueFractures::update
  out[next++] = energy_.kinetic;
  out[next++] = energy_.stored;
  out[next++] = energy_.dissipated + energy_.dissipatedState;
  out[next++] = closedBalance_;  // the balance closed at the last force evaluation
}

void Simulation::run(const std::function<void(double)>& progress,
                     const std::function<void(const Simulation&)>& onStep) {
  const double h = model_.timeStep;
  long total = std::lround(model_.endTime / h);
  long every = std::max(1L, std::lround(model_.outputInterval / h));
  recorder_.writeRow(time_);
  for (long s = steps_; s < total; ++s) {
    step();
    if (steps_ % every == 0 || steps_ == total) recorder_.writeRow(time_);
    if (onStep) onStep(*this);
    if (progress) progress(time_);
  }
  closeEnergyAtEnd();
}

std::vector<ElementEvent> Simulation::events() const {
  std::vector<ElementEvent> out = fractures_->events();
  for (size_t i = 0; i < model_.elements.size(); ++i)
    model_.elements[i]->listEvents(history_.data() + historyOffset_[i], out);
  return out;
}

}  // namespace legsim
