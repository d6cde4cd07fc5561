#include "viewer/Viewer.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "gl/GL.h"  // first: GL types without <GL/gl.h> prototypes
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "core/Clock.h"
#include "core/Error.h"
#include "gl/WindowContext.h"
#include "image/ImageIO.h"
#include "render/Counters.h"
#include "sort/Sorter.h"
#include "viewer/CameraControl.h"
#include "viewer/ContextSwitch.h"
#include "viewer/FrameInfo.h"
#include "viewer/FrameScheduler.h"
#include "viewer/ImagePresenter.h"
#include "viewer/Panel.h"
#include "viewer/ScriptRunner.h"
#include "viewer/SeriesPlayback.h"
#include "viewer/ViewState.h"

namespace ptvr::viewer {

namespace {

// A camera move counts as "in progress" this long after the last mouse motion or wheel
// step; afterwards the reduced-resolution image is refined.
constexpr double kInteractionSettleSeconds = 0.25;

ViewStart viewStart(const ViewerConfig& c) {
  ViewStart v;
  v.scene = c.start;
  v.defaultCamera = c.defaultCamera;
  v.tfName = c.tfName;
  v.renderer = c.renderer;
  v.rendererOptions = c.rendererOptions;
  v.background = c.background;
  v.arrayGiven = c.arrayGiven;
  return v;
}

// The window, its event loop and the frames: the view (ViewState) is rendered by the
// registry's renderer, presented, and the panel (Panel) drawn over it; a script
// (ScriptRunner) and a series (SeriesPlayback) advance once per loop iteration.
class Viewer : private ScriptHost {
public:
  explicit Viewer(const ViewerConfig& config)
      : config_(config), state_(viewStart(config), {&RendererRegistry::instance().entries(), sorterNames()}),
        scheduler_(config.interactiveScale), panel_(!config.start.isoSurfaces.empty()) {
    if (!config.scriptPath.empty())
      script_ = ScriptRunner(readScript(config.scriptPath, RendererRegistry::instance().entries()));
    if (config.series) startSeries(*config.series);
    window_ = createWindowContext(state_.scene().width, state_.scene().height, "ptvr view: " + config.title,
                                  /*visible=*/true, defaultGLDebug());
    auto* w = static_cast<GLFWwindow*>(window_->window());
    // Ours first: ImGui's backend chains to the callbacks installed before it.
    glfwSetWindowUserPointer(w, this);
    glfwSetCursorPosCallback(w, [](GLFWwindow* win, double x, double y) { self(win).onCursor(x, y); });
    glfwSetMouseButtonCallback(w, [](GLFWwindow* win, int button, int action, int mods) {
      self(win).onButton(button, action, mods);
    });
    glfwSetScrollCallback(w, [](GLFWwindow* win, double, double dy) { self(win).onScroll(dy); });
    glfwSetKeyCallback(w, [](GLFWwindow* win, int key, int, int action, int mods) {
      self(win).onKey(key, action, mods);
    });
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the user's folder
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(w, /*install_callbacks=*/true);
    ImGui_ImplOpenGL3_Init("#version 450 core");
    presenter_ = std::make_unique<ImagePresenter>();
    framebufferSize(fbWidth_, fbHeight_);
    state_.setSize(fbWidth_, fbHeight_);
    try {
      createRenderer();
    } catch (...) {
      shutdown();  // the destructor does not run for a throwing constructor
      throw;
    }
  }

  ~Viewer() override { shutdown(); }
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  int run() {
    while (!quit_ && !window_->shouldClose()) {
      const bool busy = script_.ready(series_.get(), scheduler_) || scheduler_.next() || scheduler_.interacting();
      if (busy)
        glfwPollEvents();
      else
        glfwWaitEventsTimeout(series_ ? series_->idleTimeout() : 0.25);
      updateInteracting();
      const auto [width, height] = windowSize();
      apply(state_.setSize(width, height));
      if (series_) series_->update(scheduler_);
      script_.tick(state_, series_.get(), scheduler_, *this);
      if (quit_) break;
      if (const auto scale = scheduler_.next()) renderFrame(*scale);
      drawWindow();
    }
    if (config_.cameraOut) cameraOut();
    return 0;
  }

private:
  void shutdown() {
    releaseCurrentContexts();
    renderer_.reset();  // its own context
    useWindow();        // GL objects are deleted in the context that made them
    presenter_.reset();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }

  // The window's context current (after a renderer's own context; see ContextSwitch.h).
  void useWindow() {
    if (glfwGetCurrentContext() == window_->window()) return;
    releaseCurrentContexts();
    window_->makeCurrent();
  }
  static Viewer& self(GLFWwindow* w) { return *static_cast<Viewer*>(glfwGetWindowUserPointer(w)); }

  void framebufferSize(int& w, int& h) const {
    window_->framebufferSize(w, h);
    w = std::max(w, 1);
    h = std::max(h, 1);
  }
  std::pair<int, int> windowSize() const {
    int w = 0, h = 0;
    framebufferSize(w, h);
    return {w, h};
  }

  // --- changes of the view ----------------------------------------------------------
  void createRenderer() {
    releaseCurrentContexts();
    renderer_.reset();
    try {
      renderer_ = RendererRegistry::instance().create(state_.renderer(), state_.rendererOptionsToCreate());
    } catch (...) {
      useWindow();
      throw;
    }
    useWindow();
    scheduler_.invalidate();
  }
  // Carries out what a change of the view asks for.
  void apply(Changes c) override {
    if (c & kRenderer) createRenderer();
    if (c & (kImage | kRenderer)) scheduler_.invalidate();
    // Only the compositing changes: re-upload, never re-render.
    if ((c & kComposite) && !fullImage_.pixels.empty() && frame_.scale == 1.0)
      presenter_->upload(fullImage_, state_.background());
    if (c & kMoving) scheduler_.setInteracting(state_.moving());
    if ((c & kLoop) && series_) series_->setLoop(state_.loop());
  }
  // The one way a `set` reaches the view, from the panel and from scripts. A renderer that
  // cannot be created leaves the view as it was (and the old renderer running).
  void set(const std::string& key, const std::string& value) override {
    const ViewState before = state_;
    const Changes c = state_.set(key, value);
    try {
      apply(c);
    } catch (...) {
      state_ = before;
      if (c & kRenderer) createRenderer();
      throw;
    }
  }
  // Panel and key actions that can fail (a renderer that cannot start) show the message
  // instead of ending the session.
  template <class F>
  void runGuarded(F&& f) {
    try {
      f();
      message_.clear();
    } catch (const Error& e) {
      showMessage(e.what());
      useWindow();
    }
  }
  void showMessage(const std::string& m) {
    message_ = m;
    std::cerr << "ptvr view: " << m << "\n";
  }

  // --- the time series ---------------------------------------------------------------
  void startSeries(const Series& series) {
    SeriesPlayback::Events events;
    events.shown = [this](const TetMesh& mesh, std::size_t, bool topologyChanged, const std::string& message) {
      apply(state_.showMesh(mesh, topologyChanged));
      if (!message.empty()) showMessage(message);
    };
    // A script's step that cannot be read ends the session at its line.
    events.failed = [this](const std::string& error) {
      if (const std::string* where = script_.waitingOn()) throw Error(*where + ": " + error);
      showMessage(error);
    };
    events.scanned = [this](const RangeScan& r) {
      for (const auto& e : r.errors) std::cerr << "ptvr view: --tf-range global: skipped " << e << "\n";
      if (r.scanned == 0) return;
      apply(state_.setRange(r.range.lo, r.range.hi));
      std::cerr << "ptvr view: --tf-range global: [" << r.range.lo << ", " << r.range.hi << "] over " << r.scanned
                << " steps\n";
    };
    series_ = std::make_unique<SeriesPlayback>(series, config_.tfRange == "global", std::move(events));
    apply(state_.showMesh(series_->mesh(), false));
  }

  // --- rendering ---------------------------------------------------------------------
  void renderFrame(double scale) {
    Scene s = state_.scene();
    s.width = std::max(1, int(std::lround(s.width * scale)));
    s.height = std::max(1, int(std::lround(s.height * scale)));
    // Reduced frames are the interaction's: transfer-function tables may lag a drag
    // (Scene::interactive); the full-scale frame after it waits for them.
    s.interactive = scale < 1.0;
    FrameStats stats;
    const auto t0 = Clock::now();
    releaseCurrentContexts();
    ImageRGBA image;
    try {
      image = renderer_->render(s, stats);
    } catch (...) {
      useWindow();
      throw;
    }
    frame_.renderSeconds = secondsSince(t0);
    useWindow();
    const auto t1 = Clock::now();
    presenter_->upload(image, state_.background());
    glFinish();  // so that the upload time is the upload's, not the next frame's
    frame_.presentSeconds = secondsSince(t1);
    frame_.stats = std::move(stats);
    frame_.scale = scale;
    ++frame_.rendered;
    if (scale == 1.0)
      fullImage_ = std::move(image);
    else
      ++frame_.reduced;
    scheduler_.rendered(scale);
    if (config_.stats) printStats(s);
  }
  void printStats(const Scene& s) const {
    std::ostringstream os;
    os << std::fixed << std::setprecision(2) << "frame " << frame_.rendered << ": " << s.width << "x" << s.height
       << " (scale " << frame_.scale << "), render " << frame_.renderSeconds * 1e3
       << " ms, present (composite + upload) " << frame_.presentSeconds * 1e3 << " ms;";
    if (series_)
      os << " step " << series_->step() << ", io wait " << series_->ioWait() * 1e3 << " ms, decode "
         << series_->decode() * 1e3 << " ms;";
    for (const auto& [name, sec] : frame_.stats.phases) os << " " << name << " " << sec * 1e3 << " ms";
    // A drag's frame that drew with the last edit's tables while they rebuild.
    for (const auto& [name, value] : frame_.stats.counters)
      if (name == counter::kTfTablesPending && value > 0) os << "; " << name;
    std::cerr << os.str() << "\n";
  }
  const ImageRGBA& fullImage() {
    if (!scheduler_.current()) renderFrame(1.0);
    return fullImage_;
  }

  void drawWindow() {
    useWindow();
    framebufferSize(fbWidth_, fbHeight_);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fbWidth_, fbHeight_);
    const glm::vec3 bg = state_.background();
    glClearColor(bg.r, bg.g, bg.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    presenter_->draw(fbWidth_, fbHeight_);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const PanelRequests requests = panel_.draw(state_, series_.get(), scheduler_, frame_, message_);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (!pendingWindowShot_.empty()) {
      writeImage(readBackBuffer(fbWidth_, fbHeight_), pendingWindowShot_);
      std::cerr << "ptvr view: wrote " << pendingWindowShot_ << " (the window, panel included)\n";
      pendingWindowShot_.clear();
    }
    window_->swapBuffers();
    ++frame_.windowFrames;
    carryOut(requests);
  }
  // What the user asked for in the panel's frame.
  void carryOut(const PanelRequests& r) {
    if (r.interacting) {
      moved(r.changes);  // an editor drag renders at the interactive scale, as a camera drag
    } else {
      apply(r.changes);
    }
    for (const auto& [key, value] : r.sets) runGuarded([&] { set(key, value); });
    if (r.loadTf) loadTf(r.loadTf->first, r.loadTf->second);
    if (r.screenshot) runGuarded([&] { keyScreenshot(); });
    if (r.interactiveScale) {
      const bool interacting = scheduler_.interacting();
      scheduler_ = FrameScheduler(*r.interactiveScale);
      scheduler_.setInteracting(interacting);
    }
    if (!r.error.empty()) showMessage(r.error);
  }

  // --- what scripts and keys do beyond the view (ScriptHost) --------------------------
  void screenshot(const std::string& path) override {
    writeImage(fullImage(), path, state_.background());
    std::cerr << "ptvr view: wrote " << path << " (" << fullImage_.width << "x" << fullImage_.height
              << ", the renderer's image)\n";
  }
  void windowShot(const std::string& path) override { pendingWindowShot_ = path; }
  void quit() override { quit_ = true; }
  void keyScreenshot() { screenshot(config_.screenshotPrefix + "-" + std::to_string(++screenshots_) + ".png"); }
  // The view as `ptvr render` options (scene/ViewArgs.h): a render of the line is this
  // view, renderer parameters, transfer function and background included.
  // An edited transfer function is saved first (<screenshot prefix>-tf-<n>.json), so
  // that the line's --tf is a file that holds it.
  void loadTf(const std::string& path, const std::string& presetName) override {
    runGuarded([&] { apply(state_.loadTf(path, presetName)); });
  }
  void cameraOut() override {
    if (state_.tfEdited()) {
      const std::string path = config_.screenshotPrefix + "-tf-" + std::to_string(++tfSaves_) + ".json";
      state_.saveTf(path);
      std::cerr << "ptvr view: saved the edited transfer function to " << path << "\n";
    }
    std::cout << scene::formatViewArgs(state_.viewArgs(series_ != nullptr)) << std::endl;
  }

  // --- input -------------------------------------------------------------------------
  void onCursor(double x, double y) {
    const double dx = x - cursorX_, dy = y - cursorY_;
    cursorX_ = x;
    cursorY_ = y;
    if (drag_ == Drag::None || (dx == 0 && dy == 0)) return;
    int ww = 1, wh = 1;
    glfwGetWindowSize(static_cast<GLFWwindow*>(window_->window()), &ww, &wh);
    ww = std::max(ww, 1);
    wh = std::max(wh, 1);
    Changes c = kNoChange;
    switch (drag_) {
      case Drag::Orbit: c = state_.orbit(-dx / ww * kOrbitDegreesPerWindow, dy / wh * kOrbitDegreesPerWindow); break;
      case Drag::Pan: c = state_.pan(dx / ww, -dy / wh); break;
      case Drag::Zoom: c = state_.zoom(std::exp(-2.0 * dy / wh)); break;
      case Drag::None: break;
    }
    moved(c);
  }
  void onButton(int button, int action, int mods) {
    if (action == GLFW_RELEASE) {
      drag_ = Drag::None;
      return;
    }
    if (ImGui::GetIO().WantCaptureMouse) return;
    if (button == GLFW_MOUSE_BUTTON_LEFT)
      drag_ = (mods & GLFW_MOD_SHIFT) ? Drag::Pan : Drag::Orbit;
    else if (button == GLFW_MOUSE_BUTTON_MIDDLE)
      drag_ = Drag::Pan;
    else if (button == GLFW_MOUSE_BUTTON_RIGHT)
      drag_ = Drag::Zoom;
  }
  void onScroll(double dy) {
    if (ImGui::GetIO().WantCaptureMouse || dy == 0) return;
    moved(state_.zoom(std::pow(1.1, dy)));
  }
  // A mouse camera move: rendered at the interactive scale until it settles.
  void moved(Changes c) {
    lastMotion_ = Clock::now();
    scheduler_.setInteracting(true);
    apply(c);
  }
  void onKey(int key, int action, int mods) {
    if (action == GLFW_RELEASE || ImGui::GetIO().WantCaptureKeyboard) return;
    if ((mods & GLFW_MOD_CONTROL) && (key == GLFW_KEY_Z || key == GLFW_KEY_Y)) {  // the editor's undo / redo
      runGuarded([&] { apply(key == GLFW_KEY_Z ? state_.undoTf() : state_.redoTf()); });
      return;
    }
    if (key == GLFW_KEY_LEFT || key == GLFW_KEY_RIGHT) {  // held down: keeps stepping
      if (series_) series_->stepBy(key == GLFW_KEY_LEFT ? -1 : +1);
      return;
    }
    if (action != GLFW_PRESS) return;
    switch (key) {
      case GLFW_KEY_SPACE:
        if (series_) series_->togglePlay();
        break;
      case GLFW_KEY_R: apply(state_.resetCamera()); break;
      case GLFW_KEY_S: runGuarded([&] { keyScreenshot(); }); break;
      case GLFW_KEY_H:
        panel_.toggleHelp();
        std::cout << keyBindings() << std::flush;
        break;
      case GLFW_KEY_Q:
      case GLFW_KEY_ESCAPE: quit_ = true; break;
      default: break;
    }
  }
  void updateInteracting() {
    if (!scheduler_.interacting() || state_.moving()) return;
    if (secondsSince(lastMotion_) > kInteractionSettleSeconds) scheduler_.setInteracting(false);
  }

  enum class Drag { None, Orbit, Pan, Zoom };

  ViewerConfig config_;
  ViewState state_;
  FrameScheduler scheduler_;
  Panel panel_;
  ScriptRunner script_;
  std::unique_ptr<SeriesPlayback> series_;  // null: one mesh

  std::unique_ptr<WindowContext> window_;
  std::unique_ptr<ImagePresenter> presenter_;
  std::unique_ptr<Renderer> renderer_;
  int fbWidth_ = 1, fbHeight_ = 1;

  ImageRGBA fullImage_;
  FrameInfo frame_;
  int screenshots_ = 0;
  int tfSaves_ = 0;
  std::string pendingWindowShot_;
  bool quit_ = false;
  std::string message_;

  Drag drag_ = Drag::None;
  double cursorX_ = 0, cursorY_ = 0;
  Clock::time_point lastMotion_ = Clock::now();
};

}  // namespace

std::string keyBindings() {
  return "  left drag         orbit (azimuth / elevation about the focal point)\n"
         "  shift+left, middle drag   pan\n"
         "  wheel, right drag zoom\n"
         "  r                 reset to the default camera\n"
         "  space             play / pause (a time series)\n"
         "  left, right       step back / forward (held: keeps stepping)\n"
         "  s                 screenshot (the renderer's image, PNG)\n"
         "  ctrl+z, ctrl+y    undo / redo a transfer-function edit\n"
         "  h                 show / hide these keys\n"
         "  q, Escape         quit\n";
}

int runViewer(const ViewerConfig& config) {
  if (!config.start.mesh) throw Error("runViewer: no mesh");
  if (!(config.interactiveScale > 0 && config.interactiveScale <= 1))
    throw Error("--interactive-scale: must lie in (0, 1]");
  Viewer viewer(config);
  return viewer.run();
}

}  // namespace ptvr::viewer
