//! The HTTP side: the embedded page, the run's layout, the event stream of frames, one
//! robot's posterior, (replays) any tick on request, and (live runs) the run's pace,
//! which the page may hold. axum on a tokio runtime of one
//! thread of its own, so the producer never runs async code and never waits for it.

use std::convert::Infallible;
use std::net::SocketAddr;
use std::sync::Arc;

use axum::Router;
use axum::extract::{Path, Query, State};
use axum::http::{StatusCode, header};
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{Html, IntoResponse, Json, Response};
use axum::routing::{get, post};
use serde::Deserialize;

use crate::board::{Board, frame_json, frame_view};
use crate::faults::{FaultDesk, FaultRequest};
use crate::layout::Layout;
use crate::pace::{PaceCommand, PaceControl};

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
    access: Arc<Access>,
    /// Event streams open now.
    streams: Arc<std::sync::atomic::AtomicUsize>,
    /// A live run's pace and faults, which the page may steer; `None` for a replay.
    steering: Option<Steering>,
}

/// What a live page may do to its run: hold its pace, inject faults.
#[derive(Clone)]
pub struct Steering {
    /// The pace (`POST /pace`).
    pub pace: Arc<PaceControl>,
    /// Faults for the launcher (`POST /fault`).
    pub faults: Arc<FaultDesk>,
}

/// At most this many connections at once: a page and its event stream take two, and what
/// comes beyond gets `503` and is closed (19,980 idle connections once took every file
/// descriptor of the monitor that serves the view).
pub const MAX_CONNECTIONS: usize = 64;

/// At most this many event streams at once (each gets a frame several times a second).
pub const MAX_STREAMS: usize = 16;

/// A request whose headers have not all come within this long is dropped, and so is a
/// connection that sends nothing for this long.
pub const HEADER_TIMEOUT: std::time::Duration = std::time::Duration::from_secs(5);

/// The most points of the curves one event carries: a client that joins late gets the
/// newest of them, never the whole history at once.
pub const MAX_POINTS_PER_EVENT: usize = 4096;

/// Who may ask (`docs/security.md`). On a loopback address only this machine can connect,
/// but any page open in its browser can make it send requests, under any host name that
/// resolves to 127.0.0.1 (DNS rebinding): the `Host` header must then name loopback. On
/// any other address a token is needed besides, which the URL printed at the start carries
/// (`?token=`; then a cookie), or an `Authorization: Bearer` header.
#[derive(Debug, Clone)]
pub struct Access {
    /// The token every request needs, if one is.
    pub token: Option<String>,
    /// Whether the `Host` header must name loopback.
    pub loopback_host: bool,
}

impl Access {
    /// What serving on `addr` requires; `token` is the one to require off loopback (a new
    /// one if `None`).
    pub fn for_address(addr: &SocketAddr, token: Option<String>) -> Self {
        if addr.ip().is_loopback() {
            Self {
                token: None,
                loopback_host: true,
            }
        } else {
            Self {
                token: Some(token.unwrap_or_else(new_token)),
                loopback_host: false,
            }
        }
    }

    /// Why `request` is refused, if it is.
    fn refusal(&self, headers: &axum::http::HeaderMap, query: Option<&str>) -> Option<String> {
        if self.loopback_host {
            let host = headers
                .get(header::HOST)
                .and_then(|h| h.to_str().ok())
                .unwrap_or("");
            if !is_loopback_host(host) {
                return Some(format!(
                    "refused: Host {host:?} is not this machine's loopback (this view answers \
                     only pages of http://127.0.0.1 or http://localhost)"
                ));
            }
        }
        let token = self.token.as_deref()?;
        let given = query
            .into_iter()
            .flat_map(|q| q.split('&'))
            .find_map(|kv| kv.strip_prefix("token="))
            .map(str::to_string)
            .or_else(|| {
                headers
                    .get(header::AUTHORIZATION)
                    .and_then(|h| h.to_str().ok())
                    .and_then(|h| h.strip_prefix("Bearer "))
                    .map(str::to_string)
            })
            .or_else(|| {
                headers
                    .get_all(header::COOKIE)
                    .iter()
                    .filter_map(|h| h.to_str().ok())
                    .flat_map(|h| h.split(';'))
                    .find_map(|c| {
                        c.trim()
                            .strip_prefix(&format!("{TOKEN_COOKIE}="))
                            .map(str::to_string)
                    })
            });
        match given {
            Some(g) if constant_time_eq(g.as_bytes(), token.as_bytes()) => None,
            Some(_) => Some("refused: wrong token".into()),
            None => Some(
                "refused: this live view needs its token; open the URL the run printed \
                 (http://ADDR/?token=...)"
                    .into(),
            ),
        }
    }
}

const TOKEN_COOKIE: &str = "swarm_token";

/// Whether `host` (a `Host` header: a name or address, maybe with a port) is loopback.
fn is_loopback_host(host: &str) -> bool {
    let name = if let Some(rest) = host.strip_prefix('[') {
        rest.split(']').next().unwrap_or("")
    } else {
        host.rsplit_once(':').map_or(host, |(h, _)| h)
    };
    name.eq_ignore_ascii_case("localhost")
        || name
            .parse::<std::net::IpAddr>()
            .is_ok_and(|ip| ip.is_loopback())
}

/// 128 random bits as hex, from the operating system's generator: a live view's token.
pub fn new_token() -> String {
    use std::io::Read;
    let mut bytes = [0u8; 16];
    std::fs::File::open("/dev/urandom")
        .and_then(|mut f| f.read_exact(&mut bytes))
        .expect("the system's random numbers");
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

fn constant_time_eq(a: &[u8], b: &[u8]) -> bool {
    a.len() == b.len() && a.iter().zip(b).fold(0u8, |acc, (x, y)| acc | (x ^ y)) == 0
}

/// Refuses what [`Access`] refuses (403, saying why); a page opened with `?token=` gets
/// the token as a cookie, so its own requests carry it.
async fn guard(
    State(app): State<App>,
    request: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    let query = request.uri().query().map(str::to_string);
    if let Some(why) = app.access.refusal(request.headers(), query.as_deref()) {
        return (StatusCode::FORBIDDEN, why).into_response();
    }
    let mut response = next.run(request).await;
    if let (Some(token), Some(q)) = (&app.access.token, &query)
        && q.split('&')
            .any(|kv| kv.strip_prefix("token=") == Some(token.as_str()))
        && let Ok(cookie) = axum::http::HeaderValue::from_str(&format!(
            "{TOKEN_COOKIE}={token}; HttpOnly; SameSite=Strict; Path=/"
        ))
    {
        response.headers_mut().append(header::SET_COOKIE, cookie);
    }
    response
}

/// Why a view could not start serving.
#[derive(Debug, thiserror::Error)]
pub enum ServeError {
    /// Its address could not be listened on (taken, not this machine's, no permission).
    #[error("serving on {addr}: {source}")]
    Bind {
        /// The address asked for.
        addr: String,
        /// What the system said.
        #[source]
        source: std::io::Error,
    },
    /// Its thread could not be started.
    #[error("starting the view's thread: {0}")]
    Thread(#[source] std::io::Error),
}

/// A running server; dropping it stops it.
pub struct Server {
    addr: SocketAddr,
    token: Option<String>,
    stop: Option<tokio::sync::oneshot::Sender<()>>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Server {
    /// Serves `layout` and `board` on `addr` (port 0: any free port). Binds before it
    /// returns, so a taken address is an error here. Who may ask follows from the address
    /// ([`Access::for_address`]).
    pub fn start(
        addr: &str,
        layout: Layout,
        board: Arc<Board>,
        posterior_of: Option<PosteriorOf>,
    ) -> Result<Self, ServeError> {
        Self::start_with_token(addr, layout, board, posterior_of, None)
    }

    /// [`Server::start`], requiring `token` (if given) where a token is required.
    pub fn start_with_token(
        addr: &str,
        layout: Layout,
        board: Arc<Board>,
        posterior_of: Option<PosteriorOf>,
        token: Option<String>,
    ) -> Result<Self, ServeError> {
        Self::serve_app(addr, layout, board, posterior_of, token, None)
    }

    /// The live view of a running run: [`Server::start_with_token`], and the page may
    /// pause, step and pace the run (`POST /pace`) and inject faults (`POST /fault`)
    /// through `steering`.
    pub fn start_live(
        addr: &str,
        layout: Layout,
        board: Arc<Board>,
        token: Option<String>,
        steering: Steering,
    ) -> Result<Self, ServeError> {
        Self::serve_app(addr, layout, board, None, token, Some(steering))
    }

    fn serve_app(
        addr: &str,
        layout: Layout,
        board: Arc<Board>,
        posterior_of: Option<PosteriorOf>,
        token: Option<String>,
        steering: Option<Steering>,
    ) -> Result<Self, ServeError> {
        let bind = |source| ServeError::Bind {
            addr: addr.to_string(),
            source,
        };
        let listener = std::net::TcpListener::bind(addr).map_err(bind)?;
        listener.set_nonblocking(true).map_err(bind)?;
        let bound = listener.local_addr().map_err(bind)?;
        let access = Access::for_address(&bound, token);
        let token = access.token.clone();
        let app = App {
            layout: Arc::new(layout),
            board,
            posterior_of,
            access: Arc::new(access),
            streams: Arc::default(),
            steering,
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
                    tokio::select! {
                        () = serve(listener, router(app)) => {}
                        _ = stopped => {}
                    }
                });
            })
            .map_err(ServeError::Thread)?;
        Ok(Self {
            addr: bound,
            token,
            stop: Some(stop),
            thread: Some(thread),
        })
    }

    /// Where it listens.
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// The page's address, with the token where one is needed.
    pub fn url(&self) -> String {
        match &self.token {
            Some(token) => format!("http://{}/?token={token}", self.addr),
            None => format!("http://{}/", self.addr),
        }
    }

    /// Whether requests need a token (a non-loopback address).
    pub fn needs_token(&self) -> bool {
        self.token.is_some()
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

/// The answer to a connection over [`MAX_CONNECTIONS`].
const REFUSAL: &str = "HTTP/1.1 503 Service Unavailable\r\ncontent-length: 51\r\nconnection: close\r\n\r\ntoo many connections to this view; try again later\n";

/// Accepts connections while fewer than [`MAX_CONNECTIONS`] are open (the others get a
/// `503` and are closed at once), each served with [`HEADER_TIMEOUT`] for its headers.
async fn serve(listener: tokio::net::TcpListener, router: Router) {
    use hyper_util::rt::{TokioIo, TokioTimer};
    let open = Arc::new(tokio::sync::Semaphore::new(MAX_CONNECTIONS));
    loop {
        let Ok((stream, _)) = listener.accept().await else {
            tokio::time::sleep(std::time::Duration::from_millis(10)).await;
            continue;
        };
        let Ok(permit) = open.clone().try_acquire_owned() else {
            // Refused here and now, without a task: a new socket's send buffer is empty,
            // so the whole refusal fits, and the descriptor is closed before the next
            // accept (a flood cannot pile up refused connections in this process).
            let _ = stream.try_write(REFUSAL.as_bytes());
            drop(stream);
            continue;
        };
        let service = hyper_util::service::TowerToHyperService::new(router.clone());
        tokio::spawn(async move {
            let _ = hyper::server::conn::http1::Builder::new()
                .timer(TokioTimer::new())
                .header_read_timeout(HEADER_TIMEOUT)
                .serve_connection(TokioIo::new(stream), service)
                .await;
            drop(permit);
        });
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
        .route("/pace", get(pace_state).post(pace_command))
        .route("/fault", post(fault_command))
        .route("/favicon.ico", get(|| async { StatusCode::NO_CONTENT }))
        .layer(axum::middleware::from_fn_with_state(app.clone(), guard))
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

/// The pace the page asked for; 404 where there is none to hold (a replay).
async fn pace_state(State(app): State<App>) -> Response {
    match &app.steering {
        Some(steering) => Json(steering.pace.state()).into_response(),
        None => (StatusCode::NOT_FOUND, "a replay has no pace to hold").into_response(),
    }
}

/// Refuses a request another page sent: its `Origin` names another site than the `Host`
/// it was sent to. Together with a JSON body (`Content-Type: application/json`, else
/// 415), which a browser asks first whether another page may post and this server never
/// allows, only a page of this view can steer its run.
fn foreign_origin(headers: &axum::http::HeaderMap, what: &str) -> Option<Response> {
    let origin = headers.get(header::ORIGIN)?;
    let host = headers
        .get(header::HOST)
        .and_then(|h| h.to_str().ok())
        .unwrap_or("");
    (origin.to_str().ok() != Some(format!("http://{host}").as_str())).then(|| {
        (
            StatusCode::FORBIDDEN,
            format!("refused: {what} from this view's own page only"),
        )
            .into_response()
    })
}

/// Takes in a [`PaceCommand`] from the page (see [`foreign_origin`]).
async fn pace_command(
    State(app): State<App>,
    headers: axum::http::HeaderMap,
    body: Result<Json<PaceCommand>, axum::extract::rejection::JsonRejection>,
) -> Response {
    let Some(steering) = &app.steering else {
        return (StatusCode::NOT_FOUND, "a replay has no pace to hold").into_response();
    };
    if let Some(refused) = foreign_origin(&headers, "the pace is set") {
        return refused;
    }
    let command = match body {
        Ok(Json(command)) => command,
        Err(rejection) => return rejection.into_response(),
    };
    match steering.pace.apply(command) {
        Ok(()) => Json(steering.pace.state()).into_response(),
        Err(why) => (StatusCode::UNPROCESSABLE_ENTITY, why.to_string()).into_response(),
    }
}

/// Takes in a [`FaultRequest`] from the page (see [`foreign_origin`]); `202` once it is
/// queued for the run's launcher, `422` naming the field it gets wrong.
async fn fault_command(
    State(app): State<App>,
    headers: axum::http::HeaderMap,
    body: Result<Json<FaultRequest>, axum::extract::rejection::JsonRejection>,
) -> Response {
    let Some(steering) = &app.steering else {
        return (
            StatusCode::NOT_FOUND,
            "a replay has no run to inject faults into",
        )
            .into_response();
    };
    if let Some(refused) = foreign_origin(&headers, "faults are injected") {
        return refused;
    }
    let request = match body {
        Ok(Json(request)) => request,
        Err(rejection) => return rejection.into_response(),
    };
    match steering.faults.ask(request) {
        Ok(fault) => (
            StatusCode::ACCEPTED,
            Json(serde_json::json!({ "queued": fault.to_string() })),
        )
            .into_response(),
        Err(why) => (StatusCode::UNPROCESSABLE_ENTITY, why).into_response(),
    }
}

/// One event of the stream.
#[derive(serde::Serialize)]
struct EventData<'a> {
    points: &'a [crate::board::Point],
    frame: Option<crate::board::FrameView<'a>>,
    finished: bool,
    /// Robots that have said hello (the start-up, before the first tick).
    connected: u32,
    /// The pace the page asked for (a live run only).
    pace: Option<crate::pace::PaceState>,
    /// Faults handed on to the launcher so far (a live run only).
    injected: Option<Vec<crate::faults::Asked>>,
}

/// Counts a browser as looking while its stream lives (and as one of the open streams).
struct Watching(Arc<Board>, Arc<std::sync::atomic::AtomicUsize>);

impl Watching {
    fn new(board: Arc<Board>, streams: Arc<std::sync::atomic::AtomicUsize>) -> Self {
        board.watching(true);
        Self(board, streams)
    }
}

impl Drop for Watching {
    fn drop(&mut self) {
        self.0.watching(false);
        self.1.fetch_sub(1, std::sync::atomic::Ordering::AcqRel);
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
async fn events(State(app): State<App>) -> Response {
    use std::sync::atomic::Ordering;
    if app.streams.fetch_add(1, Ordering::AcqRel) >= MAX_STREAMS {
        app.streams.fetch_sub(1, Ordering::AcqRel);
        return (
            StatusCode::SERVICE_UNAVAILABLE,
            format!("refused: {MAX_STREAMS} live views are open already"),
        )
            .into_response();
    }
    event_stream(app).into_response()
}

fn event_stream(app: App) -> Sse<impl futures_util::Stream<Item = Result<Event, Infallible>>> {
    let mut interval = tokio::time::interval(app.board.frame_interval());
    interval.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    let state = Stream {
        watching: Watching::new(app.board.clone(), app.streams.clone()),
        sent: 0,
        last_tick: 0,
        interval,
        done: false,
    };
    let stream = futures_util::stream::unfold(state, move |mut s| {
        let (cells, ring) = (app.board.cells(), app.board.ring());
        let steering = app.steering.clone();
        async move {
            if s.done {
                return None;
            }
            s.interval.tick().await;
            let board = &s.watching.0;
            let finished = board.is_finished();
            // A client that joins late gets the newest points, not the whole history.
            let (points, latest, end) = board.newest_since(s.sent, MAX_POINTS_PER_EVENT);
            s.sent = end;
            let fresh = latest.filter(|f| f.tick != s.last_tick);
            if let Some(f) = &fresh {
                s.last_tick = f.tick;
            }
            s.done = finished && points.is_empty() && fresh.is_none();
            let data = serde_json::to_string(&EventData {
                points: &points,
                frame: fresh.as_deref().map(|f| frame_view(f, cells, ring)),
                finished,
                connected: board.connected(),
                pace: steering.as_ref().map(|s| s.pace.state()),
                injected: steering.as_ref().map(|s| s.faults.asked()),
            })
            .expect("an event serialises");
            Some((Ok(Event::default().data(data)), s))
        }
    });
    Sse::new(stream).keep_alive(KeepAlive::default())
}

#[cfg(test)]
mod tests {
    use super::REFUSAL;

    #[test]
    fn the_refusal_past_the_connection_bound_is_a_whole_http_answer() {
        let (head, body) = REFUSAL.split_once("\r\n\r\n").expect("a head and a body");
        assert!(head.starts_with("HTTP/1.1 503 "));
        let length = head
            .lines()
            .find_map(|l| l.strip_prefix("content-length: "))
            .and_then(|n| n.parse::<usize>().ok());
        assert_eq!(length, Some(body.len()));
    }
}
