//! The editor in the browser: [`WebHandle`] starts the same application as
//! the desktop (`casteljau_editor::EditorApp`) on a canvas, through eframe's
//! web runner and wgpu (WebGPU, or WebGL2 where there is none). The browser
//! shell adds what only a browser does: downloads for Save and Export, a
//! file picker for Open, and the scene kept in local storage between visits.
//! A few functions let page scripts and tests look inside.

use std::cell::RefCell;
use std::rc::Rc;

use casteljau_editor::actions::{Action, Group};
use casteljau_editor::app::{MenuItem, WebRequest};
use casteljau_editor::{EditorApp, Scene};
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

/// The menus and the entries of an open menu, by label, where they were drawn.
fn menu_items(app: &EditorApp) -> Vec<(String, [f32; 4])> {
    let rect = |r: egui::Rect| [r.min.x, r.min.y, r.max.x, r.max.y];
    let menus = Group::ALL.into_iter().filter_map(|g| {
        app.menu_item_rect(MenuItem::Menu(g))
            .map(|r| (g.name().to_owned(), rect(r)))
    });
    let entries = Action::ALL.into_iter().filter_map(|a| {
        app.menu_item_rect(MenuItem::Action(a))
            .map(|r| (a.label().to_owned(), rect(r)))
    });
    menus.chain(entries).collect()
}

/// The local-storage key of the scene.
const STORAGE_KEY: &str = "casteljau-scene";

/// What page scripts can read and send between frames.
#[derive(Default)]
struct Bridge {
    /// Screen positions (CSS pixels) of every control point, per object.
    handles: Vec<Vec<Option<[f32; 2]>>>,
    /// The scene after the last frame.
    scene: Scene,
    /// CPU time of the last frames, ms (smoothed).
    frame_ms: f32,
    /// The status bar's message.
    status: String,
    /// The menus and the entries of an open menu: label and rectangle.
    menu: Vec<(String, [f32; 4])>,
    /// A scene to open at the next frame (an upload or a script).
    incoming: Option<(String, String)>,
    /// Files read from a picker or a drop: their names and bytes.
    files: Vec<(String, Vec<u8>)>,
    /// The editor's context, to ask for a frame when a script sends a scene.
    ctx: Option<egui::Context>,
}

thread_local! {
    static BRIDGE: Rc<RefCell<Bridge>> = Rc::new(RefCell::new(Bridge::default()));
}

fn bridge() -> Rc<RefCell<Bridge>> {
    BRIDGE.with(Rc::clone)
}

fn storage() -> Option<web_sys::Storage> {
    web_sys::window()?.local_storage().ok().flatten()
}

/// Offers `text` as a download named `name`.
fn download(name: &str, text: &str) -> Result<(), JsValue> {
    let parts = js_sys::Array::of1(&JsValue::from_str(text));
    let blob = web_sys::Blob::new_with_str_sequence(&parts)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob)?;
    let doc = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let a: web_sys::HtmlAnchorElement = doc.create_element("a")?.dyn_into()?;
    a.set_href(&url);
    a.set_download(name);
    a.click();
    web_sys::Url::revoke_object_url(&url)
}

/// Opens a file picker; the chosen file's text arrives at a later frame.
/// Opens the browser's file picker for files matching `accept`, and hands
/// the file chosen to `chosen`.
fn pick_file(accept: &str, chosen: impl FnOnce(web_sys::File) + 'static) -> Result<(), JsValue> {
    let doc = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let input: web_sys::HtmlInputElement = doc.create_element("input")?.dyn_into()?;
    input.set_type("file");
    input.set_accept(accept);
    let picker = input.clone();
    let on_change = Closure::once_into_js(move || {
        if let Some(file) = picker.files().and_then(|f| f.get(0)) {
            chosen(file);
        }
    });
    input.set_onchange(Some(on_change.unchecked_ref()));
    // a file input in the document (hidden): every browser opens its picker
    input.style().set_property("display", "none")?;
    if let Some(body) = doc.body() {
        if let Some(old) = doc.get_element_by_id("casteljau-upload") {
            old.remove();
        }
        input.set_id("casteljau-upload");
        body.append_child(&input)?;
    }
    input.click();
    Ok(())
}

/// Asks for a scene file: its text comes back through the bridge's
/// `incoming`.
fn upload(ctx: egui::Context) -> Result<(), JsValue> {
    pick_file(".json,application/json", move |file| {
        let name = file.name();
        wasm_bindgen_futures::spawn_local(async move {
            let text = wasm_bindgen_futures::JsFuture::from(file.text()).await;
            let text = text.ok().and_then(|t| t.as_string()).unwrap_or_default();
            bridge().borrow_mut().incoming = Some((name, text));
            ctx.request_repaint();
        });
    })
}

/// Asks for a mesh file: its bytes come back through the bridge's
/// `files`.
fn upload_bytes(ctx: egui::Context, accept: &str) -> Result<(), JsValue> {
    pick_file(accept, move |file| {
        let name = file.name();
        wasm_bindgen_futures::spawn_local(async move {
            if let Ok(buf) = wasm_bindgen_futures::JsFuture::from(file.array_buffer()).await {
                let bytes = js_sys::Uint8Array::new(&buf).to_vec();
                bridge().borrow_mut().files.push((name, bytes));
                ctx.request_repaint();
            }
        });
    })
}

/// The editor with the browser shell around it.
struct WebApp {
    app: EditorApp,
    /// The scene last written to local storage.
    stored: Option<Scene>,
}

impl WebApp {
    fn new() -> Self {
        let mut app = EditorApp::new();
        app.set_path("scene.json");
        // the scene of the last visit, if it is still a valid scene
        if let Some(text) = storage().and_then(|s| s.get_item(STORAGE_KEY).ok().flatten())
            && let Ok(scene) = Scene::from_json(&text)
        {
            app.replace_scene(
                scene,
                "restored the scene of the last visit (File › New resets)",
            );
        }
        WebApp { app, stored: None }
    }
}

impl eframe::App for WebApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        // files dropped on the page, read as they arrive
        for f in ui.input(|i| i.raw.dropped_files.clone()) {
            let ctx = ui.ctx().clone();
            wasm_bindgen_futures::spawn_local(async move {
                let name = f
                    .path()
                    .file_name()
                    .map_or("dropped file".into(), |n| n.to_string_lossy().into_owned());
                match f.bytes_async().await {
                    Ok(bytes) => bridge().borrow_mut().files.push((name, bytes)),
                    Err(e) => bridge()
                        .borrow_mut()
                        .files
                        .push((format!("{name} (unreadable: {e})"), Vec::new())),
                }
                ctx.request_repaint();
            });
        }
        let files = std::mem::take(&mut bridge().borrow_mut().files);
        for (name, bytes) in files {
            casteljau_editor::io::open_dropped(&mut self.app, &name, &bytes);
        }
        let incoming = bridge().borrow_mut().incoming.take();
        if let Some((name, text)) = incoming {
            casteljau_editor::io::open_text(&mut self.app, &name, &text);
            if name == SURFACE_BENCHMARK {
                self.app.selection.object = Some(0);
                let scene = self.app.doc.scene.clone();
                self.app.viewport.frame_scene(&scene);
            }
        }
        eframe::App::ui(&mut self.app, ui, frame);
        match self.app.web_request.take() {
            Some(WebRequest::Download { name, text }) => {
                if let Err(e) = download(&name, &text) {
                    self.app.status = format!("download failed: {e:?}");
                }
            }
            Some(WebRequest::Upload) => {
                if let Err(e) = upload(ui.ctx().clone()) {
                    self.app.status = format!("no file picker: {e:?}");
                }
            }
            Some(WebRequest::UploadMesh) => {
                if let Err(e) = upload_bytes(ui.ctx().clone(), ".obj,.gltf,.glb") {
                    self.app.status = format!("no file picker: {e:?}");
                }
            }
            None => {}
        }
        // written when the scene has changed (not during a drag)
        if self.stored.as_ref() != Some(&self.app.doc.scene) && !self.app.is_gesture_active() {
            let kept = storage().map(|s| s.set_item(STORAGE_KEY, &self.app.doc.scene.to_json()));
            if let Some(Err(e)) = kept {
                // said once per change of the scene, not every frame
                self.app.status = format!(
                    "the scene is not kept in local storage ({e:?}); File › Save downloads it"
                );
            }
            self.stored = Some(self.app.doc.scene.clone());
        }
        let b = bridge();
        let mut b = b.borrow_mut();
        b.handles = (0..self.app.doc.scene.objects.len())
            .map(|o| {
                self.app
                    .handle_screen_positions(o)
                    .iter()
                    .map(|p| p.map(|p| [p.x, p.y]))
                    .collect()
            })
            .collect();
        if b.scene != self.app.doc.scene {
            b.scene.clone_from(&self.app.doc.scene);
        }
        b.frame_ms = self.app.frame_time_ms();
        b.status.clone_from(&self.app.status);
        b.menu = menu_items(&self.app);
        if b.ctx.is_none() {
            b.ctx = Some(ui.ctx().clone());
        }
    }
}

/// The running editor of a page.
#[wasm_bindgen]
pub struct WebHandle {
    runner: eframe::WebRunner,
}

#[wasm_bindgen]
impl WebHandle {
    /// A handle; call [`WebHandle::start`] with a canvas.
    #[wasm_bindgen(constructor)]
    #[expect(clippy::new_without_default, reason = "a JavaScript constructor")]
    pub fn new() -> Self {
        eframe::WebLogger::init(log::LevelFilter::Warn).ok();
        WebHandle {
            runner: eframe::WebRunner::new(),
        }
    }

    /// Starts the editor on `canvas`.
    ///
    /// # Errors
    /// When the graphics cannot be initialized.
    pub async fn start(&self, canvas: web_sys::HtmlCanvasElement) -> Result<(), JsValue> {
        self.runner
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(|_cc| Ok(Box::new(WebApp::new()))),
            )
            .await
    }

    /// Whether the editor has panicked (then the page shows the message).
    pub fn has_panicked(&self) -> bool {
        self.runner.has_panicked()
    }

    /// The panic message, if any.
    pub fn panic_message(&self) -> Option<String> {
        self.runner.panic_summary().map(|s| s.message())
    }
}

/// The screen position (CSS pixels) of control point `index` of object
/// `object` after the last frame, as `[x, y]`, or nothing.
#[wasm_bindgen]
pub fn handle_screen_pos(object: usize, index: usize) -> Option<Vec<f32>> {
    bridge()
        .borrow()
        .handles
        .get(object)?
        .get(index)
        .copied()
        .flatten()
        .map(|p| p.to_vec())
}

/// The scene as JSON after the last frame.
#[wasm_bindgen]
pub fn scene_json() -> String {
    bridge().borrow().scene.to_json()
}

/// Opens a scene given as JSON text at the next frame (a bad text keeps
/// the scene and says why in the status bar).
#[wasm_bindgen]
pub fn open_scene_json(text: String) {
    send(("script".into(), text));
}

fn send(incoming: (String, String)) {
    let b = bridge();
    let mut b = b.borrow_mut();
    b.incoming = Some(incoming);
    if let Some(ctx) = &b.ctx {
        ctx.request_repaint();
    }
}

/// Opens the benchmark scene: one cubic B-spline of `n` control points.
#[wasm_bindgen]
pub fn open_benchmark_scene(n: usize) {
    let scene = casteljau_editor::document::gallery::benchmark(n);
    send(("benchmark".into(), scene.to_json()));
}

/// Opens the surface benchmark scene: one bicubic NURBS surface of
/// `n × n` control points, selected and framed in the 3D view.
#[wasm_bindgen]
pub fn open_surface_benchmark_scene(n: usize) {
    let scene = casteljau_editor::document::gallery::surface_benchmark(n);
    send((SURFACE_BENCHMARK.into(), scene.to_json()));
}

/// The name under which the surface benchmark arrives.
const SURFACE_BENCHMARK: &str = "surface benchmark";

/// The centre (CSS pixels) of the menu or open menu entry labelled
/// `label` after the last frame, as `[x, y]`, or nothing.
#[wasm_bindgen]
pub fn menu_item_pos(label: &str) -> Option<Vec<f32>> {
    bridge()
        .borrow()
        .menu
        .iter()
        .find(|(l, _)| l == label)
        .map(|(_, r)| vec![(r[0] + r[2]) * 0.5, (r[1] + r[3]) * 0.5])
}

/// The status bar's message after the last frame.
#[wasm_bindgen]
pub fn status() -> String {
    bridge().borrow().status.clone()
}

/// The CPU time of a frame, ms (smoothed over the last frames).
#[wasm_bindgen]
pub fn frame_ms() -> f32 {
    bridge().borrow().frame_ms
}

/// The flat-array API for page scripts: [`crate::flatten_bezier_2d`] as
/// `flattenBezier2d(Float64Array coords, tol) -> Float64Array`; a bad input
/// throws an `Error` with the core's message.
#[wasm_bindgen(js_name = flattenBezier2d)]
pub fn flatten_bezier_2d_js(coords: &[f64], tol: f64) -> Result<Vec<f64>, JsError> {
    crate::flatten_bezier_2d(coords, tol).map_err(|e| JsError::new(&e.to_string()))
}
