#include "viewer/Viewer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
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
#include "core/JoinNames.h"
#include "gl/WindowContext.h"
#include "image/ImageIO.h"
#include "io/Series.h"
#include "io/TransferFunctionFile.h"
#include "play/RangeScan.h"
#include "sort/Sorter.h"
#include "play/StepMesh.h"
#include "scene/IsoOptionText.h"
#include "viewer/CameraControl.h"
#include "viewer/ContextSwitch.h"
#include "viewer/FrameScheduler.h"
#include "viewer/ImagePresenter.h"
#include "viewer/Script.h"
#include "viewer/StepLoader.h"

namespace ptvr::viewer {

namespace {

// A camera move counts as "in progress" this long after the last mouse motion or wheel
// step; afterwards the reduced-resolution image is refined.
constexpr double kInteractionSettleSeconds = 0.25;


class Viewer {
public:
  explicit Viewer(const ViewerConfig& config)
      : config_(config), scene_(config.start), scheduler_(config.interactiveScale),
        tfName_(config.tfName), baseTf_(config.start.tf),
        unitDistance_(config.start.tf.unitDistance()), rangeLo_(config.start.tf.lo()),
        rangeHi_(config.start.tf.hi()), background_(config.background),
        rendererName_(config.renderer), rendererOptions_(config.rendererOptions) {
    if (!config.scriptPath.empty()) script_ = readScript(config.scriptPath);
    if (config.series) startSeries(*config.series);
    window_ = createWindowContext(scene_.width, scene_.height, "ptvr view: " + config.title,
                                  /*visible=*/true, defaultGLDebug());
    auto* w = static_cast<GLFWwindow*>(window_->window());
    // Ours first: ImGui's backend chains to the callbacks installed before it.
    glfwSetWindowUserPointer(w, this);
    glfwSetCursorPosCallback(w, [](GLFWwindow* win, double x, double y) {
      self(win).onCursor(x, y);
    });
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
    scene_.width = fbWidth_;
    scene_.height = fbHeight_;
    try {
      createRenderer();
    } catch (...) {
      shutdown();  // the destructor does not run for a throwing constructor
      throw;
    }
  }

  ~Viewer() { shutdown(); }
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  int run() {
    while (!quit_ && !window_->shouldClose()) {
      const bool busy = (scriptPos_ < script_.size() && !scriptWaiting()) || waitFrames_ > 0 ||
                        scheduler_.next() || scheduler_.interacting();
      if (busy)
        glfwPollEvents();
      else
        glfwWaitEventsTimeout(idleTimeout());
      updateInteracting();
      checkResize();
      updateSeries();
      if (scriptWait_ && !scriptWaiting()) scriptWait_ = false;
      if (waitFrames_ > 0)
        --waitFrames_;
      else if (scriptPos_ < script_.size() && !scriptWaiting())
        runAction(script_[scriptPos_++]);
      if (quit_) break;
      if (const auto scale = scheduler_.next()) renderFrame(*scale);
      drawWindow();
    }
    if (config_.cameraOut) printCamera();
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

  std::string arrayName() const {
    return scene_.mesh->arrays.empty() ? std::string("(none)") : scene_.mesh->arrays[scene_.array].name;
  }
  void framebufferSize(int& w, int& h) const {
    window_->framebufferSize(w, h);
    w = std::max(w, 1);
    h = std::max(h, 1);
  }
  double aspect() const { return double(scene_.width) / double(scene_.height); }

  // --- state changes -------------------------------------------------------------
  void cameraChanged() {
    scene_.camera.resetClippingRange(scene_.mesh->bounds());
    scheduler_.invalidate();
  }
  void applyTf() {
    TransferFunction tf = baseTf_;
    tf.rescale(rangeLo_, rangeHi_);
    // The opacity scale multiplies every attenuation a / D, i.e. divides D.
    tf.setUnitDistance(unitDistance_ / opacityScale_);
    scene_.tf = std::move(tf);
    scheduler_.invalidate();
  }
  void setTf(const std::string& name) {
    TransferFunction tf = loadTransferFunction(name);  // Error names the preset
    if (tf.name.empty()) tf.name = name;
    baseTf_ = std::move(tf);
    tfName_ = name;
    applyTf();
  }
  void setArray(std::size_t index) {
    scene_.array = index;
    const auto r = scene_.mesh->range(index);
    rangeLo_ = r.lo;
    rangeHi_ = r.hi;
    applyTf();
  }
  void createRenderer() {
    RendererOptions ro = rendererOptions_;
    const auto& entry = RendererRegistry::instance().entries();
    const auto it = entry.find(rendererName_);
    // Keep only the modes this renderer declares (the others were set for another one).
    if (it != entry.end()) {
      std::map<std::string, std::string> params;
      for (const auto& p : it->second.params)
        if (const auto v = ro.params.find(p.key); v != ro.params.end()) params[p.key] = v->second;
      ro.params = params;
      if (!it->second.usesSorter()) ro.sorter.clear();
    }
    releaseCurrentContexts();
    renderer_.reset();
    try {
      renderer_ = RendererRegistry::instance().create(rendererName_, ro);
    } catch (...) {
      useWindow();
      throw;
    }
    useWindow();
    scheduler_.invalidate();
  }
  void set(const std::string& key, const std::string& value) {
    if (key == "tf") {
      setTf(value);
    } else if (key == "sorter") {
      const auto names = sorterNames();
      if (std::find(names.begin(), names.end(), value) == names.end()) {
        throw Error("sorter: unknown sorter '" + value + "'; valid: " + joinNames(names));
      }
      rendererOptions_.sorter = value;
      createRenderer();
    } else if (key == "renderer") {
      const std::string old = rendererName_;
      rendererName_ = value;
      try {
        createRenderer();
      } catch (...) {
        rendererName_ = old;
        throw;
      }
    } else if (key == "interp" || key == "integrate") {
      rendererOptions_.params[key] = value;
      createRenderer();
    } else if (key == "moving") {
      scriptMoving_ = value == "on";
      scheduler_.setInteracting(scriptMoving_);
    } else if (key == "opacity") {
      opacityScale_ = std::stod(value);
      applyTf();
    } else if (key == "iso") {
      scene_.isoSurfaces = value == "none" ? std::vector<IsoSurface>{} : parseIsoSurfaces("set iso", value);
      scheduler_.invalidate();
    } else if (key == "light") {
      scene_.light = parseLight("set light", value);
      scheduler_.invalidate();
    } else if (key == "volume") {
      scene_.volume = value != "off";
      scheduler_.invalidate();
    } else if (key == "loop") {
      loop_ = value == "on";
      requestSteps();
    }
  }
  void resetCamera() {
    scene_.camera = config_.defaultCamera;
    cameraChanged();
  }

  // --- the time series -------------------------------------------------------------
  void startSeries(const Series& series) {
    series_ = &series;
    seriesMesh_ = std::make_unique<StepMesh>(series);
    scene_.mesh = &seriesMesh_->mesh();
    scene_.array = 0;
    step_ = position_ = series.baseStep();
    loader_ = std::make_unique<StepLoader>(series);
    if (config_.tfRange == "global") {
      std::vector<std::size_t> all(series.size());
      for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
      scan_ = std::async(std::launch::async, [&series, all] { return scanSeriesRange(series, all); });
    }
    requestSteps();
  }
  std::size_t stepCount() const { return series_ ? series_->size() : 1; }
  // The step after (dir +1) or before (dir -1) k, wrapping around when looping.
  std::optional<std::size_t> following(std::size_t k, int dir) const {
    const std::size_t n = stepCount();
    if (dir > 0) {
      if (k + 1 < n) return k + 1;
      return loop_ && n > 1 ? std::optional<std::size_t>(0) : std::nullopt;
    }
    if (k > 0) return k - 1;
    return loop_ && n > 1 ? std::optional<std::size_t>(n - 1) : std::nullopt;
  }
  // Asks for step k; it is shown once decoded: at once when it already is, else by a
  // later updateSeries (a script's step always waits for updateSeries, whose errors name
  // the script line).
  void goTo(std::size_t k, bool takeNow = true) {
    if (!series_) return;
    target_ = k;
    position_ = k;
    targetSince_ = Clock::now();
    targetTried_ = false;
    if (takeNow) takeTarget();
    if (target_) requestSteps();
  }
  void stepBy(int dir) {
    playing_ = false;
    if (const auto k = following(position_, dir)) goTo(*k);
  }
  void togglePlay() {
    if (!series_) return;
    playing_ = !playing_;
    nextDue_ = Clock::now();
    requestSteps();
  }
  // What the loader should decode, most urgent first: the step asked for, then the next
  // steps in playing order (kPrefetchAhead of them), and the one before when paused (so
  // that stepping either way finds its step decoded).
  void requestSteps() {
    if (!loader_) return;
    constexpr int kPrefetchAhead = 2;
    std::vector<std::size_t> wanted;
    if (target_) wanted.push_back(*target_);
    std::size_t k = position_;
    for (int i = 0; i < kPrefetchAhead; ++i) {
      const auto n = following(k, +1);
      if (!n) break;
      wanted.push_back(k = *n);
    }
    if (!playing_ && scriptPlayLeft_ == 0)
      if (const auto p = following(position_, -1)) wanted.push_back(*p);
    loader_->want(wanted);
  }
  // Shows the step asked for if it has been decoded; never waits.
  void takeTarget() {
    if (!target_) return;
    std::optional<PrefetchItem> item = loader_->take(*target_);
    // I/O wait: how long the loop had to go on without the step, from the first time it
    // looked for it (0 when the loader had it ready).
    const bool first = !targetTried_;
    targetTried_ = true;
    if (!item) {
      if (first) targetSince_ = Clock::now();
      return;
    }
    ioWait_ = first ? 0.0 : secondsSince(targetSince_);
    decode_ = item->decodeSeconds;
    target_.reset();
    requestSteps();
    if (!item->data) {
      const std::string error = "step " + std::to_string(item->step) + ": " + item->error;
      if (scriptWait_) throw Error(scriptWhere_ + ": " + error);
      message_ = error;
      std::cerr << "ptvr view: " << error << "\n";
      return;
    }
    install(*item->data);
  }
  // The step's scalars into the mesh on screen, or a new mesh for a new topology
  // (play/StepMesh.h, shared with the Player).
  void install(StepData& data) {
    const auto change = seriesMesh_->install(data);
    scene_.mesh = &seriesMesh_->mesh();
    if (change) {
      message_ = "step " + std::to_string(data.step) + ": topology changed (" +
                 std::to_string(change->oldCells) + " -> " + std::to_string(change->newCells) +
                 " cells): everything uploaded again";
      std::cerr << "ptvr view: " << message_ << "\n";
      ++topologyChanges_;
      cameraChanged();  // the bounds may differ: new clipping range
    }
    step_ = data.step;
    scheduler_.invalidate();
  }
  // Once per loop: the range scan, the step asked for, and playback (the next step is
  // asked for once the current one has been rendered and, when the rate is capped, is due).
  void updateSeries() {
    if (!series_) return;
    if (scan_.valid() && scan_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
      const RangeScan r = scan_.get();
      for (const auto& e : r.errors) std::cerr << "ptvr view: --tf-range global: skipped " << e << "\n";
      if (r.scanned > 0) {
        rangeLo_ = r.range.lo;
        rangeHi_ = r.range.hi;
        applyTf();
        std::cerr << "ptvr view: --tf-range global: [" << r.range.lo << ", " << r.range.hi << "] over "
                  << r.scanned << " steps\n";
      }
    }
    takeTarget();
    const bool scripted = scriptPlayLeft_ > 0;
    if (target_ || (!playing_ && !scripted) || scheduler_.next()) return;
    if (!scripted && playRate_ > 0 && Clock::now() < nextDue_) return;
    const auto k = following(position_, +1);
    if (!k) {  // the last step, not looping
      playing_ = false;
      scriptPlayLeft_ = 0;
      return;
    }
    if (scripted) --scriptPlayLeft_;
    if (playRate_ > 0)
      nextDue_ = std::max(nextDue_ + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(1.0 / playRate_)),
                          Clock::now());
    goTo(*k);
  }
  // A script's step / play waits until its steps are shown; any script waits for the
  // global range scan (so that its images do not depend on the scan's speed).
  bool scriptWaiting() const {
    return series_ && (scan_.valid() || (scriptWait_ && (target_ || scriptPlayLeft_ > 0 || scheduler_.next())));
  }
  double idleTimeout() const {
    if (!series_ || (!playing_ && !target_ && !scan_.valid() && scriptPlayLeft_ == 0)) return 0.25;
    if (playing_ && !target_ && playRate_ > 0) {
      const double due = std::chrono::duration<double>(nextDue_ - Clock::now()).count();
      return std::clamp(due, 0.001, 0.25);
    }
    return 0.002;  // waiting for the loader or the scan
  }

  // --- rendering -----------------------------------------------------------------
  void renderFrame(double scale) {
    Scene s = scene_;
    s.width = std::max(1, int(std::lround(scene_.width * scale)));
    s.height = std::max(1, int(std::lround(scene_.height * scale)));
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
    const double renderSeconds = secondsSince(t0);
    useWindow();
    const auto t1 = Clock::now();
    presenter_->upload(image, background_);
    glFinish();  // so that the upload time is the upload's, not the next frame's
    uploadSeconds_ = secondsSince(t1);
    renderSeconds_ = renderSeconds;
    lastStats_ = std::move(stats);
    lastScale_ = scale;
    ++framesRendered_;
    if (scale == 1.0) {
      fullImage_ = std::move(image);
    } else {
      ++reducedFrames_;
    }
    scheduler_.rendered(scale);
    if (config_.stats) printStats(s);
  }
  void printStats(const Scene& s) const {
    std::ostringstream os;
    os << std::fixed << std::setprecision(2) << "frame " << framesRendered_ << ": " << s.width << "x"
       << s.height << " (scale " << lastScale_ << "), render " << renderSeconds_ * 1e3
       << " ms, present (composite + upload) " << uploadSeconds_ * 1e3 << " ms;";
    if (series_)
      os << " step " << step_ << ", io wait " << ioWait_ * 1e3 << " ms, decode " << decode_ * 1e3 << " ms;";
    for (const auto& [name, sec] : lastStats_.phases) os << " " << name << " " << sec * 1e3 << " ms";
    std::cerr << os.str() << "\n";
  }
  const ImageRGBA& fullImage() {
    if (!scheduler_.current()) renderFrame(1.0);
    return fullImage_;
  }
  void screenshot(const std::string& path) {
    writeImage(fullImage(), path, background_);
    std::cerr << "ptvr view: wrote " << path << " (" << fullImage_.width << "x" << fullImage_.height
              << ", the renderer's image)\n";
  }

  void drawWindow() {
    useWindow();
    framebufferSize(fbWidth_, fbHeight_);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fbWidth_, fbHeight_);
    glClearColor(background_.r, background_.g, background_.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    presenter_->draw(fbWidth_, fbHeight_);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    drawPanel();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (!pendingWindowShot_.empty()) {
      writeImage(readBackBuffer(fbWidth_, fbHeight_), pendingWindowShot_);
      std::cerr << "ptvr view: wrote " << pendingWindowShot_ << " (the window, panel included)\n";
      pendingWindowShot_.clear();
    }
    window_->swapBuffers();
    ++windowFrames_;
  }

  // --- the panel -----------------------------------------------------------------
  static bool combo(const char* label, std::string& value, const std::vector<std::string>& items,
                    const char* emptyLabel = "(default)") {
    bool changed = false;
    if (ImGui::BeginCombo(label, value.empty() ? emptyLabel : value.c_str())) {
      for (const auto& item : items) {
        const bool selected = item == value;
        if (ImGui::Selectable(item.empty() ? emptyLabel : item.c_str(), selected)) {
          changed = item != value;
          value = item;
        }
        if (selected) ImGui::SetItemDefaultFocus();
      }
      ImGui::EndCombo();
    }
    return changed;
  }

  void drawPanel() {
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.8f);
    ImGui::Begin("ptvr view", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::PushItemWidth(160);
    drawTimePanel();
    const auto& entries = RendererRegistry::instance().entries();
    std::string name = rendererName_;
    if (combo("renderer", name, RendererRegistry::instance().names())) runGuarded([&] { set("renderer", name); });
    if (const auto it = entries.find(rendererName_); it != entries.end()) {
      if (it->second.usesSorter()) {
        std::string sorter =
            rendererOptions_.sorter.empty() ? it->second.defaultSorter : rendererOptions_.sorter;
        if (combo("sorter", sorter, sorterNames())) {
          rendererOptions_.sorter = sorter;
          runGuarded([&] { createRenderer(); });
        }
      }
      for (const auto& p : it->second.params) {
        std::string v = rendererOptions_.params.count(p.key) ? rendererOptions_.params[p.key] : p.values[0];
        if (combo(p.key.c_str(), v, p.values)) runGuarded([&] { set(p.key, v); });
      }
    }
    ImGui::Separator();
    std::vector<std::string> presets = shippedPresetNames();
    if (!isShippedPreset(tfName_)) presets.insert(presets.begin(), tfName_);
    std::string tf = tfName_;
    if (combo("tf", tf, presets)) runGuarded([&] { setTf(tf); });
    float opacity = float(opacityScale_);
    if (ImGui::SliderFloat("opacity scale", &opacity, 0.01f, 100.0f, "%.3g",
                           ImGuiSliderFlags_Logarithmic) && opacity > 0) {
      opacityScale_ = opacity;
      applyTf();
    }
    float range[2] = {float(rangeLo_), float(rangeHi_)};
    const float speed = std::max(1e-6f, float(std::abs(rangeHi_ - rangeLo_)) * 0.002f);
    if (ImGui::DragFloat2("scalar range", range, speed, 0, 0, "%.4g") && range[0] <= range[1]) {
      rangeLo_ = range[0];
      rangeHi_ = range[1];
      applyTf();
    }
    if (ImGui::Button("data range")) setArray(scene_.array);
    if (scene_.mesh->arrays.size() > 1) {
      std::vector<std::string> arrays;
      for (const auto& a : scene_.mesh->arrays) arrays.push_back(a.name);
      std::string array = arrays[scene_.array];
      if (combo("array", array, arrays))
        setArray(std::size_t(std::find(arrays.begin(), arrays.end(), array) - arrays.begin()));
    } else {
      ImGui::Text("array: %s", arrayName().c_str());
    }
    float bg[3] = {background_.r, background_.g, background_.b};
    if (ImGui::ColorEdit3("background", bg)) {
      background_ = {bg[0], bg[1], bg[2]};
      // Only the compositing changes: re-upload, never re-render.
      if (!fullImage_.pixels.empty() && lastScale_ == 1.0) presenter_->upload(fullImage_, background_);
    }
    float iscale = float(scheduler_.interactiveScale());
    if (ImGui::SliderFloat("interactive scale", &iscale, 0.1f, 1.0f, "%.2f")) {
      const bool interacting = scheduler_.interacting();
      scheduler_ = FrameScheduler(iscale);
      scheduler_.setInteracting(interacting);
    }
    if (ImGui::Button("reset camera (r)")) resetCamera();
    ImGui::SameLine();
    if (ImGui::Button("screenshot (s)")) runGuarded([&] { keyScreenshot(); });
    ImGui::PopItemWidth();

    drawIsoPanel();

    if (ImGui::CollapsingHeader("frame", ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::Text("%d x %d at scale %.2f%s", int(std::lround(scene_.width * lastScale_)),
                  int(std::lround(scene_.height * lastScale_)), lastScale_,
                  scheduler_.interacting() ? " (moving)" : "");
      for (const auto& [phase, sec] : lastStats_.phases) ImGui::Text("%-10s %8.2f ms", phase.c_str(), sec * 1e3);
      ImGui::Text("%-10s %8.2f ms  (the renderer's wall time)", "render", renderSeconds_ * 1e3);
      ImGui::Text("%-10s %8.2f ms  (composite + texture upload)", "present", uploadSeconds_ * 1e3);
      if (series_) {
        ImGui::Text("%-10s %8.2f ms  (step %zu: shown late by, waiting for the loader)", "io wait",
                    ioWait_ * 1e3, step_);
        ImGui::Text("%-10s %8.2f ms  (the loader thread's read + decode)", "decode", decode_ * 1e3);
        if (topologyChanges_ > 0) ImGui::Text("topology changes %d", topologyChanges_);
      }
      for (const auto& [counter, v] : lastStats_.counters) ImGui::Text("%s: %.10g", counter.c_str(), v);
      ImGui::Text("frames rendered %d (%d reduced), window frames %d", framesRendered_, reducedFrames_,
                  windowFrames_);
      ImGui::Text("cells %zu", scene_.mesh->cellCount());
      if (ImGui::Button("count visibility violations")) runGuarded([&] { countViolations(); });
      if (!violations_.empty()) ImGui::TextUnformatted(violations_.c_str());
    }
    if (showHelp_ && ImGui::CollapsingHeader("keys (h)", ImGuiTreeNodeFlags_DefaultOpen))
      ImGui::TextUnformatted(keyBindings().c_str());
    if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
    ImGui::End();
  }
  // Time controls: the step and its time, play/pause, step, loop, scrub, the rate cap.
  void drawTimePanel() {
    if (!series_ || !ImGui::CollapsingHeader("time", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const std::size_t n = series_->size();
    ImGui::Text("step %zu of %zu (0..%zu), time %.6g", step_, n, n - 1, series_->step(step_).time);
    if (ImGui::Button("|<")) {
      playing_ = false;
      goTo(0);
    }
    ImGui::SameLine();
    if (ImGui::Button("<")) stepBy(-1);
    ImGui::SameLine();
    if (ImGui::Button(playing_ ? "pause" : "play ")) togglePlay();
    ImGui::SameLine();
    if (ImGui::Button(">")) stepBy(+1);
    ImGui::SameLine();
    if (ImGui::Button(">|")) {
      playing_ = false;
      goTo(n - 1);
    }
    ImGui::SameLine();
    if (ImGui::Checkbox("loop", &loop_)) requestSteps();
    int k = int(position_);
    if (ImGui::SliderInt("step", &k, 0, int(n - 1)) && k >= 0 && std::size_t(k) != position_) goTo(std::size_t(k));
    ImGui::SliderFloat("rate", &playRate_, 0.0f, 60.0f, playRate_ > 0 ? "%.1f steps/s" : "as fast as it renders");
    if (target_) ImGui::Text("decoding step %zu ...", *target_);
    if (scan_.valid()) ImGui::TextUnformatted("tf range: scanning every step ...");
    ImGui::Text("%s: %s", series_->kindName().c_str(), series_->spec().c_str());
    ImGui::Separator();
  }
  // Iso-surfaces: add, remove, drag the value; colour, opacity; the light; volume on/off.
  void drawIsoPanel() {
    // Open from the start when the command line gave iso-surfaces.
    if (!ImGui::CollapsingHeader("iso-surfaces", config_.start.isoSurfaces.empty() ? 0 : ImGuiTreeNodeFlags_DefaultOpen))
      return;
    bool changed = false;
    bool volume = scene_.volume;
    if (ImGui::Checkbox("volume", &volume)) {
      scene_.volume = volume;
      changed = true;
    }
    const auto range = scene_.mesh->range(scene_.array);
    const float speed = std::max(1e-6f, float(range.hi - range.lo) * 0.002f);
    int remove = -1;
    for (std::size_t i = 0; i < scene_.isoSurfaces.size(); ++i) {
      IsoSurface& iso = scene_.isoSurfaces[i];
      ImGui::PushID(int(i));
      float value = float(iso.value);
      ImGui::PushItemWidth(110);
      if (ImGui::DragFloat("##value", &value, speed, range.lo, range.hi, "%.5g")) {
        iso.value = value;
        changed = true;
      }
      ImGui::SameLine();
      float rgb[3] = {float(iso.color.r), float(iso.color.g), float(iso.color.b)};
      if (ImGui::ColorEdit3("##colour", rgb, ImGuiColorEditFlags_NoInputs)) {
        iso.color = {rgb[0], rgb[1], rgb[2]};
        changed = true;
      }
      ImGui::SameLine();
      float opacity = float(iso.opacity);
      ImGui::PushItemWidth(70);
      if (ImGui::SliderFloat("##opacity", &opacity, 0.f, 1.f, "a %.2f")) {
        iso.opacity = opacity;
        changed = true;
      }
      ImGui::PopItemWidth();
      ImGui::PopItemWidth();
      ImGui::SameLine();
      if (ImGui::SmallButton("remove")) remove = int(i);
      ImGui::PopID();
    }
    if (remove >= 0) {
      scene_.isoSurfaces.erase(scene_.isoSurfaces.begin() + remove);
      changed = true;
    }
    if (ImGui::Button("add iso-surface")) {
      IsoSurface iso;
      iso.value = 0.5 * (double(range.lo) + double(range.hi));
      iso.color = isoPaletteColor(scene_.isoSurfaces.size());
      scene_.isoSurfaces.push_back(iso);
      changed = true;
    }
    bool head = scene_.light.headlight;
    if (ImGui::Checkbox("headlight", &head)) {
      scene_.light.headlight = head;
      if (!head) scene_.light.position = scene_.camera.position;
      changed = true;
    }
    if (!scene_.light.headlight) {
      float p[3] = {float(scene_.light.position.x), float(scene_.light.position.y),
                    float(scene_.light.position.z)};
      const float step = std::max(1e-6f, float(scene_.mesh->bounds().radius()) * 0.01f);
      if (ImGui::DragFloat3("light position", p, step)) {
        scene_.light.position = {p[0], p[1], p[2]};
        changed = true;
      }
      if (ImGui::Button("light at the camera")) {
        scene_.light.position = scene_.camera.position;
        changed = true;
      }
    }
    if (scene_.isoSurfaces.empty() && !scene_.volume) ImGui::TextUnformatted("(nothing to draw)");
    if (changed) scheduler_.invalidate();
  }
  void countViolations() {
    const auto& entry = RendererRegistry::instance().entries().at(rendererName_);
    if (!entry.usesSorter()) {
      violations_ = "this renderer draws in no sorted order";
      return;
    }
    const std::string name = rendererOptions_.sorter.empty() ? entry.defaultSorter : rendererOptions_.sorter;
    const auto v = countSorterViolations(name, *scene_.mesh, sortViewFrom(scene_.camera));
    violations_ = !v ? name + ": not counted (a GL sorter; it sorts the same centroid keys as radix)"
                     : name + ": " + std::to_string(v->faces) + " interior faces in the wrong order" +
                           (v->exact ? " (exact for this mesh and view)" : "");
  }
  // Panel edits that can fail (a renderer that cannot start) show the message instead
  // of ending the session.
  template <class F>
  void runGuarded(F&& f) {
    try {
      f();
      message_.clear();
    } catch (const Error& e) {
      message_ = e.what();
      std::cerr << "ptvr view: " << e.what() << "\n";
      useWindow();
    }
  }

  // --- input ---------------------------------------------------------------------
  void onCursor(double x, double y) {
    const double dx = x - cursorX_, dy = y - cursorY_;
    cursorX_ = x;
    cursorY_ = y;
    if (drag_ == Drag::None || (dx == 0 && dy == 0)) return;
    int ww = 1, wh = 1;
    glfwGetWindowSize(static_cast<GLFWwindow*>(window_->window()), &ww, &wh);
    ww = std::max(ww, 1);
    wh = std::max(wh, 1);
    switch (drag_) {
      case Drag::Orbit:
        orbit(scene_.camera, -dx / ww * kOrbitDegreesPerWindow, dy / wh * kOrbitDegreesPerWindow);
        break;
      case Drag::Pan:
        pan(scene_.camera, dx / ww, -dy / wh, aspect());
        break;
      case Drag::Zoom:
        zoom(scene_.camera, std::exp(-2.0 * dy / wh));
        break;
      case Drag::None:
        break;
    }
    lastMotion_ = Clock::now();
    scheduler_.setInteracting(true);
    cameraChanged();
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
    zoom(scene_.camera, std::pow(1.1, dy));
    lastMotion_ = Clock::now();
    scheduler_.setInteracting(true);
    cameraChanged();
  }
  void onKey(int key, int action, int /*mods*/) {
    if (action == GLFW_RELEASE || ImGui::GetIO().WantCaptureKeyboard) return;
    if (key == GLFW_KEY_LEFT || key == GLFW_KEY_RIGHT) {  // held down: keeps stepping
      stepBy(key == GLFW_KEY_LEFT ? -1 : +1);
      return;
    }
    if (action != GLFW_PRESS) return;
    switch (key) {
      case GLFW_KEY_SPACE: togglePlay(); break;
      case GLFW_KEY_R: resetCamera(); break;
      case GLFW_KEY_S: runGuarded([&] { keyScreenshot(); }); break;
      case GLFW_KEY_H:
        showHelp_ = !showHelp_;
        std::cout << keyBindings() << std::flush;
        break;
      case GLFW_KEY_Q:
      case GLFW_KEY_ESCAPE: quit_ = true; break;
      default: break;
    }
  }
  void keyScreenshot() { screenshot(config_.screenshotPrefix + "-" + std::to_string(++screenshots_) + ".png"); }
  void updateInteracting() {
    if (!scheduler_.interacting() || scriptMoving_) return;
    if (secondsSince(lastMotion_) > kInteractionSettleSeconds) scheduler_.setInteracting(false);
  }
  void checkResize() {
    int w = 0, h = 0;
    framebufferSize(w, h);
    if (w == scene_.width && h == scene_.height) return;
    scene_.width = w;
    scene_.height = h;
    scheduler_.invalidate();
  }

  // --- the script ----------------------------------------------------------------
  void runAction(const ScriptAction& a) {
    using K = ScriptAction::Kind;
    try {
      switch (a.kind) {
        case K::Orbit: orbit(scene_.camera, a.a, a.b); cameraChanged(); break;
        case K::Zoom: zoom(scene_.camera, a.a); cameraChanged(); break;
        case K::Pan: pan(scene_.camera, a.a, a.b, aspect()); cameraChanged(); break;
        case K::Reset: resetCamera(); break;
        case K::Set: set(a.key, a.text); break;
        case K::WaitFrames: waitFrames_ = int(a.a); break;
        case K::Screenshot: screenshot(a.text); break;
        case K::WindowShot: pendingWindowShot_ = a.text; break;
        case K::CameraOut: printCamera(); break;
        case K::Quit: quit_ = true; break;
        case K::Step:
          requireSeries(a);
          if (std::size_t(a.a) >= stepCount())
            throw Error("step: " + std::to_string(std::size_t(a.a)) + ": the series has " +
                        std::to_string(stepCount()) + " steps (0.." + std::to_string(stepCount() - 1) + ")");
          playing_ = false;
          scriptWhere_ = a.where;
          scriptWait_ = true;
          goTo(std::size_t(a.a), /*takeNow=*/false);
          break;
        case K::Play:
          requireSeries(a);
          playing_ = false;
          scriptWhere_ = a.where;
          scriptWait_ = true;
          scriptPlayLeft_ = int(a.a);
          requestSteps();
          break;
      }
    } catch (const Error& e) {
      throw Error(a.where + ": " + e.what());
    }
  }
  void requireSeries(const ScriptAction& a) const {
    if (!series_)
      throw Error(std::string(a.kind == ScriptAction::Kind::Step ? "step" : "play") +
                  ": the viewer shows one mesh, not a time series");
  }
  // The view as CLI options: the camera and size, and the iso-surfaces, light and volume
  // when they differ from the defaults (quoted for a POSIX shell).
  void printCamera() const {
    std::cout << scene_.camera.toOptions() << " --size " << scene_.width << "," << scene_.height;
    if (!scene_.isoSurfaces.empty()) std::cout << " --iso '" << formatIsoSurfaces(scene_.isoSurfaces) << "'";
    if (!scene_.volume) std::cout << " --volume off";
    const Light& l = scene_.light;
    const Light defaults;
    if (!l.headlight || l.ambient != defaults.ambient || l.diffuse != defaults.diffuse ||
        l.specular != defaults.specular || l.shininess != defaults.shininess) {
      std::cout << std::setprecision(17) << " --light ";
      if (l.headlight)
        std::cout << "headlight";
      else
        std::cout << l.position.x << "," << l.position.y << "," << l.position.z;
      std::cout << ":" << l.ambient << "," << l.diffuse << "," << l.specular << "," << l.shininess;
    }
    std::cout << std::endl;
  }

  enum class Drag { None, Orbit, Pan, Zoom };

  ViewerConfig config_;
  Scene scene_;
  FrameScheduler scheduler_;
  std::string tfName_;
  TransferFunction baseTf_;
  double unitDistance_;
  double rangeLo_, rangeHi_;
  double opacityScale_ = 1.0;
  glm::vec3 background_;
  std::string rendererName_;
  RendererOptions rendererOptions_;

  std::unique_ptr<WindowContext> window_;
  std::unique_ptr<ImagePresenter> presenter_;
  std::unique_ptr<Renderer> renderer_;
  int fbWidth_ = 1, fbHeight_ = 1;

  ImageRGBA fullImage_;
  FrameStats lastStats_;
  double renderSeconds_ = 0, uploadSeconds_ = 0, lastScale_ = 1.0;
  int framesRendered_ = 0, reducedFrames_ = 0, windowFrames_ = 0, screenshots_ = 0;

  std::vector<ScriptAction> script_;
  std::size_t scriptPos_ = 0;
  int waitFrames_ = 0;
  std::string pendingWindowShot_;
  bool quit_ = false, showHelp_ = false, scriptMoving_ = false;
  std::string message_;
  std::string violations_;

  // The time series (config_.series): the mesh on screen is ours.
  const Series* series_ = nullptr;
  std::unique_ptr<StepMesh> seriesMesh_;
  std::unique_ptr<StepLoader> loader_;
  std::size_t step_ = 0;               // the step on screen
  std::size_t position_ = 0;           // the step last asked for (playback goes on from it)
  std::optional<std::size_t> target_;  // asked for, not decoded yet
  Clock::time_point targetSince_ = Clock::now();
  bool targetTried_ = false;           // takeTarget looked for target_ at least once
  Clock::time_point nextDue_ = Clock::now();
  bool playing_ = false, loop_ = true;
  float playRate_ = 10.0f;             // steps per second at most; 0: as fast as it renders
  double ioWait_ = 0, decode_ = 0;     // of the step on screen
  int topologyChanges_ = 0;
  std::future<RangeScan> scan_;        // --tf-range global
  int scriptPlayLeft_ = 0;             // a script's `play N`: steps still to show
  bool scriptWait_ = false;            // a script's step / play is not done yet
  std::string scriptWhere_;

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
