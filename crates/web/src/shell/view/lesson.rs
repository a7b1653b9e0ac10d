//! The lessons panel: the list of built-in lessons (links `?lesson=<name>`),
//! the step shown (title, text, question, answer: text only, from the worker's answer),
//! the highlighted target (`.lesson-target`) and presenter mode (`body.presenter`;
//! the target's section is `.lesson-show`, everything else of the results hidden).
//! Also its listeners: the buttons and the presenter keys on the document.

use crate::core::lessons::lesson_key;
use crate::core::model::Model;
use crate::core::msg::{LessonMsg, Msg};
use crate::shell::dom::{self, by_id, listen, set_text, JsResult};
use crate::shell::send::Sender;
use wasm_bindgen::JsCast;
use web_sys::{Document, Element, HtmlElement, KeyboardEvent};

const TARGET_CLASS: &str = "lesson-target";
const SHOW_CLASS: &str = "lesson-show";

/// Wire the panel's buttons and the keys. The lesson list is in `index.html` (building it parsed every built-in lesson at the start, 45 ms of the start task at 4×
/// CPU); `tests::index_html_lists_every_builtin_lesson` keeps it equal to the library.
pub fn build(doc: &Document, d: &Sender) -> JsResult<()> {
    let buttons = [
        ("lesson-prev", LessonMsg::Prev),
        ("lesson-next", LessonMsg::Next),
        ("lesson-leave", LessonMsg::Leave),
        ("lesson-show-answer", LessonMsg::ShowAnswer),
        ("lesson-play", LessonMsg::PlayStep),
        ("lesson-presenter", LessonMsg::Presenter),
    ];
    for (id, msg) in buttons {
        let el: HtmlElement = by_id(doc, id)?;
        let d = d.clone();
        listen(&el, "click", move |_: web_sys::Event| {
            d.send(Msg::Lesson(msg.clone()))
        })?;
    }
    let copy: HtmlElement = by_id(doc, "lesson-copy")?;
    let d1 = d.clone();
    listen(&copy, "click", move |_: web_sys::Event| {
        d1.send(Msg::CopyLink)
    })?;
    let d2 = d.clone();
    let body = doc.body().ok_or("no body")?;
    let body2 = body.clone();
    listen(doc, "keydown", move |ev: KeyboardEvent| {
        if !body2.class_list().contains("in-lesson") || ev.alt_key() || ev.ctrl_key() {
            return;
        }
        let tag = ev
            .target()
            .and_then(|t| t.dyn_into::<Element>().ok())
            .map(|e| e.tag_name())
            .unwrap_or_default();
        if let Some(msg) = lesson_key(&ev.key(), &tag) {
            ev.prevent_default();
            d2.send(Msg::Lesson(msg));
        }
    })
}

/// Show the model's lesson state.
pub fn show(m: &Model) {
    if let Err(e) = try_show(m) {
        dom::log_error("cannot show the lesson", &e);
    }
}

fn try_show(m: &Model) -> JsResult<()> {
    let doc = dom::document()?;
    let body = doc.body().ok_or("no body")?;
    let s = &m.lesson;
    let inside = s.link.is_some();
    toggle(&body, "in-lesson", inside)?;
    toggle(&body, "presenter", inside && s.presenter)?;
    let alert: HtmlElement = by_id(&doc, "lesson-alert")?;
    set_text(&alert, s.error.as_deref().unwrap_or(""));
    dom::set_hidden(&alert, s.error.is_none());
    let list: HtmlElement = by_id(&doc, "lesson-list")?;
    dom::set_hidden(&list, inside);
    let panel: HtmlElement = by_id(&doc, "lesson-step")?;
    dom::set_hidden(&panel, !inside);
    let panel = crate::core::lessons::panel_id(s.info.panel);
    highlight(
        &doc,
        inside.then_some(s.info.target.as_str()),
        inside.then_some(panel),
    )?;
    let Some(link) = &s.link else {
        return Ok(());
    };
    let text = |id: &str, t: &str| -> JsResult<HtmlElement> {
        let el: HtmlElement = by_id(&doc, id)?;
        set_text(&el, t);
        Ok(el)
    };
    text("lesson-title", &s.info.title)?;
    text(
        "lesson-counter",
        &format!("Step {} of {}", link.step, s.info.count),
    )?;
    let a = s.answer.as_ref();
    let body_text = a.map_or("Computing this step…", |a| a.text.as_str());
    let p = text("lesson-text", body_text)?;
    p.set_attribute("data-step", &link.step.to_string())?;
    p.set_attribute("aria-busy", if a.is_some() { "false" } else { "true" })?;
    let question = a.and_then(|a| a.question.as_ref());
    let q = question.map(|q| q.text.as_str());
    let qe = text("lesson-question", q.unwrap_or(""))?;
    dom::set_hidden(&qe, q.is_none());
    let show: HtmlElement = by_id(&doc, "lesson-show-answer")?;
    dom::set_hidden(&show, q.is_none() || s.answer_shown);
    let ans = question
        .map(|q| q.answer.as_str())
        .filter(|_| s.answer_shown);
    let ae = text("lesson-answer", ans.unwrap_or(""))?;
    dom::set_hidden(&ae, ans.is_none());
    by_id::<HtmlElement>(&doc, "lesson-presenter")?
        .set_attribute("aria-pressed", if s.presenter { "true" } else { "false" })?;
    by_id::<HtmlElement>(&doc, "lesson-prev")?
        .toggle_attribute_with_force("disabled", link.step <= 1)?;
    by_id::<HtmlElement>(&doc, "lesson-next")?
        .toggle_attribute_with_force("disabled", link.step >= s.info.count)?;
    Ok(())
}

fn toggle(el: &Element, class: &str, on: bool) -> JsResult<()> {
    el.class_list().toggle_with_force(class, on).map(|_| ())
}

/// Move `.lesson-target` to `target` and `.lesson-show` to what presenter mode shows:
/// the target's control row, figure and section (a closed `<details>` around it is
/// opened) and the step's panel. A target that was not highlighted before is
/// scrolled into view.
fn highlight(doc: &Document, target: Option<&str>, panel: Option<&str>) -> JsResult<()> {
    let el = target.and_then(|t| doc.get_element_by_id(t));
    let was = el
        .as_ref()
        .is_some_and(|e| e.class_list().contains(TARGET_CLASS));
    for class in [TARGET_CLASS, SHOW_CLASS] {
        while let Some(old) = doc.query_selector(&format!(".{class}"))? {
            old.class_list().remove_1(class)?;
        }
    }
    let Some(el) = el else {
        return Ok(());
    };
    el.class_list().add_1(TARGET_CLASS)?;
    for sel in [".param", "figure", "section", "details", "aside"] {
        if let Some(up) = el.closest(sel)? {
            up.class_list().add_1(SHOW_CLASS)?;
            if sel == "details" {
                up.set_attribute("open", "")?;
            }
        }
    }
    if let Some(p) = panel.and_then(|p| doc.get_element_by_id(p)) {
        p.class_list().add_1(SHOW_CLASS)?;
    }
    if !was {
        let opts = web_sys::ScrollIntoViewOptions::new();
        opts.set_block(web_sys::ScrollLogicalPosition::Nearest);
        el.scroll_into_view_with_scroll_into_view_options(&opts);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use aeropad_lessons::Library;

    /// The page no longer builds its lesson list from the library; the list in
    /// index.html must name every built-in lesson, in order, with its title.
    #[test]
    fn index_html_lists_every_builtin_lesson() {
        let html = include_str!("../../../../../index.html");
        let start = html
            .find(r#"<ul id="lesson-list""#)
            .expect("the lesson list");
        let end = start + html[start..].find("</ul>").expect("its end");
        let listed: Vec<String> = html[start..end]
            .lines()
            .filter(|l| l.trim_start().starts_with("<li>"))
            .map(|l| l.trim().to_owned())
            .collect();
        let lib = Library::builtin().expect("the built-in lessons parse");
        let expected: Vec<String> = lib
            .lessons()
            .iter()
            .map(|l| {
                format!(
                    r#"<li><a href="?lesson={0}" data-lesson="{0}">{1}</a></li>"#,
                    l.name, l.title
                )
            })
            .collect();
        assert_eq!(listed, expected);
    }
}
