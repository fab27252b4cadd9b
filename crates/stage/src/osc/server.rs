//! The OSC listener: a thread reading UDP datagrams, decoding them and handing each packet
//! on with the moment it arrived. Malformed packets are counted (never fatal); the thread
//! stops when the server is dropped.

use std::net::{SocketAddr, UdpSocket};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use super::codec::{decode, Packet};

/// What the listener has seen, shared with the window.
#[derive(Debug, Default)]
pub struct Counters {
    /// Packets decoded.
    pub packets: AtomicU64,
    /// Packets that did not decode.
    pub malformed: AtomicU64,
    /// The last malformed packet's error.
    pub last_error: Mutex<String>,
}

/// A running listener.
pub struct Server {
    /// The address it is bound to.
    pub addr: SocketAddr,
    /// Its counts.
    pub counters: Arc<Counters>,
    stop: Arc<AtomicBool>,
    thread: Option<std::thread::JoinHandle<()>>,
}

/// Why the listener could not start.
#[derive(Debug, thiserror::Error)]
#[error("cannot listen for OSC on {addr}: {cause}; give another --osc PORT (or ADDRESS:PORT)")]
pub struct BindError {
    /// What was asked.
    pub addr: String,
    /// The system's words.
    pub cause: std::io::Error,
}

/// `PORT` (on 127.0.0.1) or `ADDRESS:PORT`.
pub fn parse_addr(text: &str) -> Result<SocketAddr, String> {
    if let Ok(port) = text.parse::<u16>() {
        return Ok(SocketAddr::from(([127, 0, 0, 1], port)));
    }
    text.parse::<SocketAddr>().map_err(|_| {
        format!("`{text}` is not a port or ADDRESS:PORT; write --osc 9000 or --osc 0.0.0.0:9000")
    })
}

impl Server {
    /// Listen on `addr`; each decoded packet goes to `on_packet` with its arrival time.
    pub fn start(
        addr: SocketAddr,
        on_packet: impl Fn(Packet, Instant) + Send + 'static,
    ) -> Result<Self, BindError> {
        let bind_err = |cause| BindError {
            addr: addr.to_string(),
            cause,
        };
        let socket = UdpSocket::bind(addr).map_err(bind_err)?;
        // Wakes the thread a few times a second to see whether it should stop.
        socket
            .set_read_timeout(Some(Duration::from_millis(100)))
            .map_err(bind_err)?;
        let addr = socket.local_addr().map_err(bind_err)?;
        let counters = Arc::new(Counters::default());
        let stop = Arc::new(AtomicBool::new(false));
        let thread = {
            let (counters, stop) = (counters.clone(), stop.clone());
            std::thread::Builder::new()
                .name("osc".into())
                .spawn(move || listen(&socket, &counters, &stop, on_packet))
                .map_err(bind_err)?
        };
        Ok(Self {
            addr,
            counters,
            stop,
            thread: Some(thread),
        })
    }
}

fn listen(
    socket: &UdpSocket,
    counters: &Counters,
    stop: &AtomicBool,
    on_packet: impl Fn(Packet, Instant),
) {
    // The largest UDP payload.
    let mut buf = vec![0u8; 65_536];
    while !stop.load(Ordering::Relaxed) {
        let n = match socket.recv_from(&mut buf) {
            Ok((n, _)) => n,
            Err(_) => continue,
        };
        let at = Instant::now();
        match decode(&buf[..n]) {
            Ok(p) => {
                counters.packets.fetch_add(1, Ordering::Relaxed);
                on_packet(p, at);
            }
            Err(e) => {
                counters.malformed.fetch_add(1, Ordering::Relaxed);
                if let Ok(mut last) = counters.last_error.lock() {
                    *last = e.to_string();
                }
            }
        }
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::codec::{encode, Arg, Message};
    use super::*;

    #[test]
    fn ports_and_addresses_parse_and_the_default_is_loopback() {
        assert_eq!(parse_addr("9000").unwrap().to_string(), "127.0.0.1:9000");
        assert_eq!(
            parse_addr("0.0.0.0:57120").unwrap().to_string(),
            "0.0.0.0:57120"
        );
        assert!(parse_addr("nine").unwrap_err().contains("--osc 9000"));
        assert!(parse_addr("70000").is_err());
    }

    #[test]
    fn packets_arrive_in_order_and_malformed_ones_are_counted() {
        let (tx, rx) = std::sync::mpsc::channel();
        let server = Server::start(parse_addr("0").unwrap(), move |p, _| {
            let _ = tx.send(p);
        })
        .unwrap();
        let sender = UdpSocket::bind("127.0.0.1:0").unwrap();
        let m = Packet::Message(Message {
            address: "/uBlend".into(),
            args: vec![Arg::Float(0.5)],
        });
        sender.send_to(b"garbage", server.addr).unwrap();
        sender.send_to(&encode(&m), server.addr).unwrap();
        let got = rx.recv_timeout(Duration::from_secs(10)).unwrap();
        assert_eq!(got, m);
        // UDP on loopback keeps order: the garbage came first, so it is counted by now.
        assert_eq!(server.counters.malformed.load(Ordering::Relaxed), 1);
        assert_eq!(server.counters.packets.load(Ordering::Relaxed), 1);
        assert!(server
            .counters
            .last_error
            .lock()
            .unwrap()
            .contains("multiple of 4"));
    }

    #[test]
    fn a_taken_port_says_so() {
        let taken = UdpSocket::bind("127.0.0.1:0").unwrap();
        let err = Server::start(taken.local_addr().unwrap(), |_, _| {})
            .err()
            .unwrap();
        assert!(err.to_string().contains("give another --osc PORT"), "{err}");
    }
}
