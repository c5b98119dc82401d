// Self-registration of built-in engines (core/Registry.hpp). This executable links the core's
// objects only, no engine: it fails to link if the core refers to any engine symbol, and the
// registry must hold exactly the engine defined below, registered by its one line.
#include "core/Error.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include <catch2/catch.hpp>

namespace {

// Counts its steps; its parameter shows up in the registry's documentation like any engine's.
class StepCounter : public spall::Engine {
public:
  explicit StepCounter(spall::Params& p)
      : by_(p.integer("by", 1, spall::Range::closed(1, 10), "increment per step [-]")) {}
  spall::Stage stage() const override { return spall::Stage::Output; }
  void step(spall::Scene&) override { count += by_; }
  std::int64_t count = 0;

private:
  std::int64_t by_;
};

SPALL_REGISTER_ENGINE(StepCounter, "step_counter", "counts steps (registration test)");

} // namespace

TEST_CASE("an engine defined in a test file registers itself with one line", "[registry]") {
  const spall::Registry& r = spall::Registry::builtins();
  // The core alone registers nothing: the one engine is the one above.
  REQUIRE(r.names() == std::vector<std::string>{"step_counter"});
  CHECK(r.summary("step_counter") == "counts steps (registration test)");
  CHECK(spall::Registry::global().has("step_counter"));

  spall::Config c;
  c.set("counter.by=3");
  spall::Params p(c, "counter");
  auto e = r.create("step_counter", p);
  CHECK(e->label() == "counter");
  CHECK_NOTHROW(c.checkAllUsed());
  auto* counter = dynamic_cast<StepCounter*>(e.get());
  REQUIRE(counter != nullptr);
  spall::Scene s;
  counter->step(s);
  counter->step(s);
  CHECK(counter->count == 6);
}

TEST_CASE("an unknown engine name lists the registered ones", "[registry]") {
  spall::Config c;
  spall::Params p(c, "x");
  CHECK_THROWS_WITH(spall::Registry::builtins().create("nope", p),
                    Catch::Contains("unknown engine 'nope' (known: step_counter;"));
}
