//! Aeropad's page (main thread, compiled to wasm by Trunk): parameter controls from the
//! model's key table, the shareable URL, the link to the model worker, the four steady
//! charts and the teaching lab (operating point, step-force lab, stability, schematic,
//! tuning, pins), the design map, the pressure map, the classroom features and the
//! lessons (guided demos).
//!
//! # Map
//!
//! Two rooms: [`core`], the page as plain data and pure logic (no `web-sys`,
//! `js-sys` or `wasm-bindgen`; tested natively with `cargo test -p aeropad-web`), and
//! [`shell`], the thin DOM side. The shell depends on the core, never the reverse.
//!
//! [`core`]:
//! - [`core::msg`]: [`core::msg::Msg`], everything that can happen (controls, charts,
//!   worker, timers), with each feature's own messages.
//! - [`core::model`]: [`core::model::Model`], the page's whole state as plain data.
//! - [`core::update`]: [`core::update::update`]`(&mut Model, Msg) -> Effects`, the one
//!   place logic runs; it hands each message to its feature's room (`update_at`: the
//!   same at the message's time and pixel ratio). Inside it: `redraw` (which canvases
//!   are drawn when), `url` (the address bar's pace), `timer` (one timer at a time),
//!   `drawn` (the layouts a draw hands back, for picking and hover), and the tests of
//!   the page's behaviour (`tests/`).
//! - [`core::effects`]: [`core::effects::Effects`], what the shell must do afterwards.
//! - [`core::controls`]: parameters, presets, the lab's inputs and the pins.
//! - [`core::charts`]: picking and keyboard navigation on the steady charts, frames and
//!   the step animation; `canvases` (the charts' canvases by id, sets of them),
//!   `near` (which canvases are far from the screen: a draw leaves them out and they
//!   are drawn, one a frame, when they come near), `pick`, `dress` (the scene as the
//!   page draws it).
//! - [`core::worker`]: the worker link's logic (answers, loss and restart);
//!   `request` (curve requests, each watched), `schedule` (coalescing, watchdog),
//!   `accept` (an answer becomes the drawn scene).
//! - [`core::state`]: the URL state (parameters, preset, load, step, pins, the design
//!   map's view `map`/`dlo`/`dhi`/`dtol` in `design`, link problems in `problem`).
//! - [`core::map`]: the design map's state: its pool members and their tasks, the cells
//!   coarse-to-fine, cursor and design inputs; `update` drives it, `text` words its
//!   panels, `scene` makes its chart.
//! - [`core::film`]: the film-model choice (URL `film`), the pressure map (the
//!   operating point on the drawn curve, the newest-only field request slot, its
//!   texts; `scene`: its chart) and its messages.
//! - [`core::lessons`]: the lesson shown as plain data, its URL
//!   (`lesson=&step=&presenter=1`), the presenter keys and presenter mode's chart
//!   zoom; its messages in `update`; its text comes from the worker
//!   (`ToWorker::Lesson`), never from the page.
//! - [`core::classroom`]: embed mode, the live region, which chart an SVG download
//!   is for, the charts with a description and a table (`Described`: the steady
//!   charts, the pressure map, the design map; `text` says what each shows); its
//!   messages in `update`.
//! - [`core::lab`] (lab texts, animation clock), [`core::fmt`], [`core::csv`],
//!   [`core::memo`] (the canvas backend's string cache).
//!
//! [`shell`] (each piece turns events into messages or effects into DOM writes):
//! - [`shell::app`]: `start()`, the dispatcher (borrows the page once per message,
//!   queues re-entrant sends) and `apply` of the effects. The only piece that knows it.
//! - [`shell::send`]: [`shell::send::Sender`], what every other piece sends through.
//! - [`shell::wire`]: every long-lived listener → one `Msg`.
//! - [`shell::worker`]: `link` (the model worker: spawn, post, terminate; its events →
//!   `Msg` tagged with the worker's number) and `rehearsal` (the page's code run in
//!   the worker once, so the page finds it compiled).
//! - [`shell::timing`]: the one requestAnimationFrame helper (at most one pending
//!   frame → a frame message) and the one timer helper (timeout → a `Msg`).
//! - [`shell::view`]: each panel's DOM writes (controls, readout, lab panel, pins,
//!   alerts; `lesson`: the lessons panel, the highlighted target, presenter mode).
//! - [`shell::charts`] (the steady charts; `root`: every canvas's drawing area and
//!   message; `canvas`: the backend every chart draws through, plotters-canvas with
//!   batched strokes and context state written only when it changes),
//!   [`shell::lab`] (step charts, schematic, dynamic stiffness),
//!   [`shell::film`] (the pressure map), [`shell::map`] (`#chart-map`, the map's
//!   panels and listeners; `pool`: the map's workers, their events → map messages
//!   tagged with member and start number).
//! - [`shell::classroom`]: the classroom features' elements and listeners: SVG
//!   downloads, descriptions and tables of every chart alike.
//! - [`shell::export`] (address bar, clipboard, CSV, PNG), [`shell::ui`] (the elements,
//!   looked up by id; the parameter controls are written into `index.html` from `KEYS`
//!   by the test in `ui/html.rs`), [`shell::dom`], [`shell::test_hook`].
//!
//! # The one direction
//!
//! ```text
//! DOM event / worker message / timer ─▶ Msg ─▶ Sender ─▶ update(&mut Model, Msg)
//!        ▲                                                      │ Effects
//!        └── wire / link / timing ◀── worker, timers, URL, view, draw ◀─┘ (apply)
//! ```
//!
//! # How to add …
//!
//! - **a parameter**: a row of `KEYS`, then `UPDATE_GOLDEN=1 cargo test -p aeropad-web`
//!   writes its control into `index.html` (and the charts' previews, if the default
//!   curves change).
//! - **a control**: an element in `index.html` and [`shell::ui::Ui`]; a message
//!   variant; one line in [`shell::wire`]; its case in its feature's update (change the
//!   model, call `worker::request::state_changed` when the request or URL must
//!   follow); a `Render` variant if it needs DOM writes.
//! - **a chart**: a canvas in `index.html`/[`shell::ui`]; a `Draw` flag in
//!   [`core::effects`] set by `update`; its drawing in [`shell::charts`] or
//!   [`shell::lab`] through `shell::charts::root::canvas_root` (which skips a canvas
//!   that is not laid out).
//! - **a worker message**: a variant in `aeropad_worker::protocol`; its case in
//!   `core::worker` (curve requests are posted only through `worker::request::post`,
//!   which arms the watchdog; the pressure map's `Field` requests only through
//!   `film::update::post_field`, unwatched, while no curve request is out; a lesson
//!   step's `ToWorker::Lesson` from `lessons::update`, also unwatched).
//!
//! Test hooks on `<body>`: `data-render-seq` (steady redraws), `data-curves-seq` (steady
//! redraws that show a new worker answer, not hover/resize/lab redraws),
//! `data-worker-gen` (workers started); `aria-busy` on `#charts` (a request in flight
//! or waiting); `data-worker-ms`, `data-primary-ms` on `#status` (the drawn answer's
//! worker times); `data-field-seq` (fields drawn), `data-field-ms` on `#chart-pressure`;
//! `data-stale` on a chart canvas that a draw left out because it was far from the
//! screen (it is drawn, and the attribute goes, when the canvas comes near);
//! `data-map-cells`, `data-map-first-ms`, `data-map-done-ms`, `data-design-ms` (the
//! design map).

#![warn(missing_docs)]

pub mod core;
pub mod shell;
