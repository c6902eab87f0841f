//! The HTTP side: the embedded page, the run's layout, the event stream of frames, one
//! robot's posterior, and (replays) any tick on request. axum on a tokio runtime of one
//! thread of its own, so the producer never runs async code and never waits for it.

use std::convert::Infallible;
use std::net::SocketAddr;
use std::sync::Arc;

use axum::Router;
use axum::extract::{Path, Query, State};
use axum::http::{StatusCode, header};
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{Html, IntoResponse, Json, Response};
use axum::routing::get;
use serde::Deserialize;

use crate::board::{Board, frame_json, frame_view};
use crate::layout::Layout;

/// The page and its script and style, compiled into the binary.
const INDEX: &str = include_str!("../assets/index.html");
const SCRIPT: &str = include_str!("../assets/app.js");
const STYLE: &str = include_str!("../assets/style.css");

/// Robot `robot`'s posterior at `tick`, for a replay (which keeps no posteriors: it
/// recomputes them from the robot's bits).
pub type PosteriorOf = Arc<dyn Fn(usize, u32) -> Option<Vec<f64>> + Send + Sync>;

#[derive(Clone)]
struct App {
    layout: Arc<Layout>,
    board: Arc<Board>,
    posterior_of: Option<PosteriorOf>,
}

/// A running server; dropping it stops it.
pub struct Server {
    addr: SocketAddr,
    stop: Option<tokio::sync::oneshot::Sender<()>>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Server {
    /// Serves `layout` and `board` on `addr` (port 0: any free port). Binds before it
    /// returns, so a taken address is an error here.
    pub fn start(
        addr: &str,
        layout: Layout,
        board: Arc<Board>,
        posterior_of: Option<PosteriorOf>,
    ) -> Result<Self, String> {
        let listener =
            std::net::TcpListener::bind(addr).map_err(|e| format!("serving on {addr}: {e}"))?;
        listener
            .set_nonblocking(true)
            .map_err(|e| format!("serving on {addr}: {e}"))?;
        let bound = listener
            .local_addr()
            .map_err(|e| format!("serving on {addr}: {e}"))?;
        let app = App {
            layout: Arc::new(layout),
            board,
            posterior_of,
        };
        let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
        let thread = std::thread::Builder::new()
            .name("view".into())
            .spawn(move || {
                let runtime = match tokio::runtime::Builder::new_current_thread()
                    .enable_io()
                    .enable_time()
                    .build()
                {
                    Ok(r) => r,
                    Err(e) => {
                        tracing::error!("view: no runtime: {e}");
                        return;
                    }
                };
                runtime.block_on(async move {
                    let listener = match tokio::net::TcpListener::from_std(listener) {
                        Ok(l) => l,
                        Err(e) => {
                            tracing::error!("view: {e}");
                            return;
                        }
                    };
                    let served = axum::serve(listener, router(app))
                        .with_graceful_shutdown(async {
                            let _ = stopped.await;
                        })
                        .await;
                    if let Err(e) = served {
                        tracing::error!("view: {e}");
                    }
                });
            })
            .map_err(|e| format!("starting the view's thread: {e}"))?;
        Ok(Self {
            addr: bound,
            stop: Some(stop),
            thread: Some(thread),
        })
    }

    /// Where it listens.
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// The page's address.
    pub fn url(&self) -> String {
        format!("http://{}/", self.addr)
    }

    /// Blocks until the server stops (it does not by itself: for `swarm view`).
    pub fn wait(mut self) {
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        if let Some(stop) = self.stop.take() {
            let _ = stop.send(());
        }
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

fn router(app: App) -> Router {
    Router::new()
        .route("/", get(|| async { Html(INDEX) }))
        .route(
            "/app.js",
            get(|| async { asset("text/javascript", SCRIPT) }),
        )
        .route("/style.css", get(|| async { asset("text/css", STYLE) }))
        .route("/layout.json", get(layout))
        .route("/points", get(points))
        .route("/frame", get(frame))
        .route("/robot/{robot}", get(robot))
        .route("/events", get(events))
        .with_state(app)
}

fn asset(kind: &'static str, body: &'static str) -> Response {
    ([(header::CONTENT_TYPE, kind)], body).into_response()
}

async fn layout(State(app): State<App>) -> Json<Layout> {
    Json((*app.layout).clone())
}

async fn points(State(app): State<App>) -> Json<serde_json::Value> {
    let (points, _) = app.board.since(0);
    Json(serde_json::json!({ "points": points, "finished": app.board.is_finished() }))
}

#[derive(Deserialize)]
struct TickQuery {
    tick: Option<u32>,
}

async fn frame(State(app): State<App>, Query(q): Query<TickQuery>) -> Response {
    match app.board.frame(q.tick) {
        Some(f) => Json(frame_json(&f, app.board.cells(), app.board.ring())).into_response(),
        None => (StatusCode::NOT_FOUND, "no such tick").into_response(),
    }
}

async fn robot(
    State(app): State<App>,
    Path(robot): Path<usize>,
    Query(q): Query<TickQuery>,
) -> Response {
    let Some(f) = app.board.frame(q.tick) else {
        return (StatusCode::NOT_FOUND, "no such tick").into_response();
    };
    if robot >= f.truth.len() {
        return (StatusCode::NOT_FOUND, "no such robot").into_response();
    }
    let m = app.board.cells();
    let posterior: Option<Vec<f64>> = match &app.posterior_of {
        Some(of) => of(robot, f.tick),
        None => f
            .posteriors
            .get(robot * m..(robot + 1) * m)
            .map(|p| p.iter().map(|v| f64::from(*v)).collect()),
    };
    Json(serde_json::json!({
        "robot": robot,
        "tick": f.tick,
        "truth": f.truth[robot],
        "estimate": f.estimate[robot],
        "posterior": posterior,
        "target": app.layout.targets.as_ref().map(|t| t[robot]),
    }))
    .into_response()
}

/// One event of the stream.
#[derive(serde::Serialize)]
struct EventData<'a> {
    points: &'a [crate::board::Point],
    frame: Option<crate::board::FrameView<'a>>,
    finished: bool,
}

/// Counts a browser as looking while its stream lives.
struct Watching(Arc<Board>);

impl Watching {
    fn new(board: Arc<Board>) -> Self {
        board.watching(true);
        Self(board)
    }
}

impl Drop for Watching {
    fn drop(&mut self) {
        self.0.watching(false);
    }
}

struct Stream {
    watching: Watching,
    sent: usize,
    last_tick: u32,
    interval: tokio::time::Interval,
    done: bool,
}

/// At most [`crate::frames_per_s`] events a second: the new points and the newest frame. What a
/// slow browser does not take in time is never queued: the next event is built from the
/// board as it is then.
async fn events(
    State(app): State<App>,
) -> Sse<impl futures_util::Stream<Item = Result<Event, Infallible>>> {
    let mut interval = tokio::time::interval(app.board.frame_interval());
    interval.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    let state = Stream {
        watching: Watching::new(app.board.clone()),
        sent: 0,
        last_tick: 0,
        interval,
        done: false,
    };
    let stream = futures_util::stream::unfold(state, move |mut s| {
        let (cells, ring) = (app.board.cells(), app.board.ring());
        async move {
            if s.done {
                return None;
            }
            s.interval.tick().await;
            let board = &s.watching.0;
            let finished = board.is_finished();
            let (points, latest) = board.since(s.sent);
            s.sent += points.len();
            let fresh = latest.filter(|f| f.tick != s.last_tick);
            if let Some(f) = &fresh {
                s.last_tick = f.tick;
            }
            s.done = finished && points.is_empty() && fresh.is_none();
            let data = serde_json::to_string(&EventData {
                points: &points,
                frame: fresh.as_deref().map(|f| frame_view(f, cells, ring)),
                finished,
            })
            .expect("an event serialises");
            Some((Ok(Event::default().data(data)), s))
        }
    });
    Sse::new(stream).keep_alive(KeepAlive::default())
}
