# ipc/: the co-simulation protocol (protocol/) beside its two transports
# (fifo/: POSIX named pipes, tcp/: TCP), both on Boost.Asio.
