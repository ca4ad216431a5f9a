#include "bondsim/cli/cosim_options.h"

namespace bondsim::cli {

void add_cosim_options(CLI::App& sub, CosimArgs& a) {
  CLI::Option* visual =
      sub.add_option_function<std::string>(
             "--visual",
             [&a](const std::string& v) {
               a.visual_given = true;
               a.visual = v;
             },
             "exchange with a running `bondsim-visual serve`: pipe NAME or HOST:PORT (no value: the model's "
             "ipc server, else the pipe named after the model)")
          ->expected(0, 1)
          ->type_name("[NAME|HOST:PORT]");
  CLI::Option* with = sub.add_option("--with-visual", a.with_visual,
                                     "start `bondsim-visual serve SCRIPT` for this run and exchange over named pipes")
                          ->type_name("SCRIPT");
  visual->excludes(with);
  sub.add_option("--frames", a.frames, "with --with-visual: the visualizer writes frame_00000.png, ... here")
      ->type_name("DIR")
      ->needs(with);
  sub.add_option("--fps", a.fps, "with --frames: frames per second of simulated time (default 25)")
      ->check(CLI::PositiveNumber)
      ->needs(with);
  sub.add_option("--size", a.size, "with --with-visual: frame size (default 640x480)")->type_name("WxH")->needs(with);
  sub.add_option("--view", a.view,
                 "with --with-visual: the visualizer also serves the browser viewer on [HOST:]PORT (docs/viewer.md)")
      ->type_name("[HOST:]PORT")
      ->needs(with);
  sub.add_option("--visual-option", a.visual_options,
                 "with --with-visual: one more argument for `bondsim-visual serve` (repeatable), "
                 "e.g. --visual-option=--azimuth=30")
      ->type_name("ARG")
      ->allow_extra_args(false)
      ->needs(with);
  sub.add_option("--exchange", a.exchange,
                 "lockstep (each STATE waits for its PROBE: no time shift) or streaming (replies matched later)")
      ->check(CLI::IsMember({"lockstep", "streaming"}));
  sub.add_option("--on-visual-loss", a.on_loss,
                 "if the visualizer dies or stops answering: stop the run (default) or continue without it")
      ->check(CLI::IsMember({"stop", "continue"}));
  sub.add_option("--visual-timeout", a.timeout_s,
                 "seconds to wait for the visualizer to appear and for each answer (default 5)")
      ->check(CLI::PositiveNumber);
  sub.add_flag("--without-contacts", a.without_contacts,
               "run a model that receives contact pairs without a visualizer: no contact force, the "
               "received columns NaN (refused otherwise)")
      ->excludes(visual)
      ->excludes(with);
  sub.add_option("--window", a.window, "streaming: STATEs in flight at most (default 64)")->check(CLI::Range(1, 100000));
}

}  // namespace bondsim::cli
