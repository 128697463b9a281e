#include "planners/view/page.hpp"

#include "support/base64.hpp"
#include "support/error.hpp"
#include "support/files.hpp"

namespace footlab::planners::view {

namespace {

std::string escape_html(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// A script of libjs-three, with "</script" (which would end the inline element) escaped.
std::string three_script(const std::string& relative) {
  const std::filesystem::path path = std::filesystem::path(FOOTLAB_THREEJS_DIR) / relative;
  if (!std::filesystem::exists(path))
    throw InputError(path.string(), "missing: the viewer needs Debian's libjs-three (scripts/install-deps.sh)");
  std::string text = support::read_file(path);
  for (std::size_t at = 0; (at = text.find("</script", at)) != std::string::npos;) text.replace(at, 2, "<\\/");
  return "<script>\n" + text + "\n</script>\n";
}

const char* kStyle = R"(<style>
html,body{margin:0;height:100%;font-family:sans-serif;background:#f4f4f0}
#bar{display:flex;gap:.6em;align-items:center;padding:.4em .6em;flex-wrap:wrap}
#time{flex:1;min-width:12em}#view{position:relative;height:calc(100% - 5.5em)}
#view canvas{display:block}#caption{margin:0 .6em;font-size:.85em;color:#444}
#clock{font-variant-numeric:tabular-nums;min-width:8em}
</style>)";

// The player. Node names are those of planners/view/gltf.cpp (robot::link_name).
const char* kPlayer = R"(<script>
(function () {
  const status = document.getElementById('status');
  const view = document.getElementById('view');
  const bytes = Uint8Array.from(atob(document.getElementById('glb').textContent.trim()), c => c.charCodeAt(0));
  const hash = new URLSearchParams(location.hash.slice(1));
  const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.gammaOutput = true;
  renderer.gammaFactor = 2.2;
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  view.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x777766, 0.75));
  const sun = new THREE.DirectionalLight(0xffffff, 0.75);
  sun.position.set(2, 5, 3);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.02, 200);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  const side = new THREE.OrthographicCamera(-0.5, 0.5, 0.35, -0.35, 0.01, 20);
  const ui = {play: document.getElementById('play'), time: document.getElementById('time'),
              speed: document.getElementById('speed'), clock: document.getElementById('clock'),
              inset: document.getElementById('inset')};
  let mixer = null, duration = 0, now = 0, playing = true, last = null, swing = null;
  let feet = [], waist = null;

  function resize() {
    renderer.setSize(view.clientWidth, view.clientHeight);
    camera.aspect = view.clientWidth / Math.max(1, view.clientHeight);
    camera.updateProjectionMatrix();
  }
  window.addEventListener('resize', resize);

  function setTime(t) {
    now = Math.min(Math.max(t, 0), duration);
    mixer.setTime(now);
    ui.time.value = now;
    ui.clock.textContent = now.toFixed(3) + ' / ' + duration.toFixed(2) + ' s';
  }
  function setPlaying(p) {
    playing = p;
    ui.play.textContent = p ? 'pause' : 'play';
    last = null;
  }

  // The swing foot: the higher of the two by more than 1 mm (the last one while both stand).
  const a = new THREE.Vector3(), b = new THREE.Vector3(), lateral = new THREE.Vector3(), q = new THREE.Quaternion();
  function followSwingFoot() {
    feet[0].getWorldPosition(a);
    feet[1].getWorldPosition(b);
    if (Math.abs(a.y - b.y) > 0.001 || swing === null) swing = a.y > b.y ? 0 : 1;
    const foot = swing === 0 ? a : b;
    waist.getWorldQuaternion(q);
    lateral.set(0, 1, 0).applyQuaternion(q);  // the waist's left (its y axis)
    lateral.y = 0;
    lateral.normalize().multiplyScalar(feet[swing].name === 'left_foot' ? 2 : -2);
    side.position.set(foot.x + lateral.x, 0.25, foot.z + lateral.z);
    side.lookAt(foot.x, 0.25, foot.z);
  }

  function draw() {
    const w = view.clientWidth, h = view.clientHeight;
    renderer.setScissorTest(true);
    renderer.setViewport(0, 0, w, h);
    renderer.setScissor(0, 0, w, h);
    renderer.setClearColor(0xdfe5ec);
    renderer.render(scene, camera);
    if (ui.inset.checked) {
      followSwingFoot();
      const iw = Math.round(Math.min(w * 0.36, 480)), ih = Math.round(iw * 0.7);
      side.left = -0.5; side.right = 0.5; side.top = 0.35; side.bottom = -0.35;
      side.updateProjectionMatrix();
      renderer.setViewport(w - iw - 8, 8, iw, ih);
      renderer.setScissor(w - iw - 8, 8, iw, ih);
      renderer.setClearColor(0xf7f3e8);
      renderer.render(scene, side);
    }
    renderer.setScissorTest(false);
  }

  function frame(stamp) {
    if (playing && last !== null) {
      let t = now + (stamp - last) / 1000 * Number(ui.speed.value);
      if (t > duration) t = 0;
      setTime(t);
    }
    last = stamp;
    controls.update();
    draw();
    requestAnimationFrame(frame);
  }

  function failed(error) {
    status.textContent = 'error';
    console.error('footlab view: the glTF did not load: ' + error);
  }
  try {
  new THREE.GLTFLoader().parse(bytes.buffer, '', function (gltf) {
    scene.add(gltf.scene);
    const clip = gltf.animations[0];
    mixer = new THREE.AnimationMixer(gltf.scene);
    mixer.clipAction(clip).play();
    duration = clip.duration;
    feet = [gltf.scene.getObjectByName('right_foot'), gltf.scene.getObjectByName('left_foot')];
    waist = gltf.scene.getObjectByName('waist');
    const box = new THREE.Box3().setFromObject(gltf.scene), centre = box.getCenter(new THREE.Vector3());
    const size = Math.max(1.5, box.getSize(new THREE.Vector3()).length());
    controls.target.copy(centre);
    camera.position.set(centre.x - 0.35 * size, centre.y + 0.45 * size, centre.z + 0.6 * size);
    ui.time.max = duration;
    ui.time.step = 'any';
    resize();
    if (hash.has('side')) ui.inset.checked = hash.get('side') !== '0';
    setTime(hash.has('t') ? Number(hash.get('t')) : 0);
    setPlaying(!hash.has('t'));
    ui.play.addEventListener('click', () => setPlaying(!playing));
    ui.time.addEventListener('input', () => { setPlaying(false); setTime(Number(ui.time.value)); });
    status.textContent = 'ready';
    requestAnimationFrame(frame);
  }, failed);
  } catch (error) {
    failed(error);
  }
})();
</script>)";

}  // namespace

std::string viewer_page(const std::string& glb, const std::string& title, const std::string& caption) {
  std::string html = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + escape_html(title) + "</title>\n";
  html += kStyle;
  html += "</head><body>\n<div id=\"bar\"><strong>" + escape_html(title) +
          "</strong><button id=\"play\">pause</button><input id=\"time\" type=\"range\" min=\"0\" max=\"1\" value=\"0\">"
          "<span id=\"clock\"></span><label>speed <select id=\"speed\"><option>0.1</option><option>0.25</option>"
          "<option>0.5</option><option selected>1</option><option>2</option><option>4</option></select></label>"
          "<label><input id=\"inset\" type=\"checkbox\" checked> side view of the swing foot</label>"
          "<span id=\"status\">loading</span></div>\n<p id=\"caption\">" +
          escape_html(caption) + "</p>\n<div id=\"view\"></div>\n";
  html += "<script id=\"glb\" type=\"application/octet-stream\">" + support::base64(glb) + "</script>\n";
  html += three_script("three.min.js");
  html += three_script("examples/js/loaders/GLTFLoader.js");
  html += three_script("examples/js/controls/OrbitControls.js");
  html += kPlayer;
  html += "\n</body></html>\n";
  return html;
}

void write_viewer_page(const std::filesystem::path& path, const std::string& glb, const std::string& title,
                       const std::string& caption) {
  support::write_file_atomic(path, viewer_page(glb, title, caption));
}

}  // namespace footlab::planners::view
