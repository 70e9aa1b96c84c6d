/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * glovearm_sim - runs the real glovearm firmware ELF in simavr (libsimavr), bridges its UART0 to
 * a pseudo-terminal and reports the width of every servo pulse measured in emulated time.
 *
 *   glovearm_sim [--speed X] [--catch-up-ms M] [--link PATH] [--eeprom FILE] [--max-wall-s S]
 *                [--ignore-stdin] ELF
 *
 * stdout (line-buffered; one event per line, fields key=value, see docs/protocol.md):
 *   pty <slave path>                           first line: open this as the board's serial port
 *   link <path>                                when --link made a symlink to the pty
 *   pulse t_us=<emulated us> ch=<0..4> width_us=<us, 3 decimals>
 *                                              a channel's width changed by >= 1 us, or started
 *   nopulse t_us=<emulated us> ch=<0..4>       a channel that pulsed has sent none for 40 ms
 *   exit t_us=<emulated us> reason=<signal|stdin|wall-limit|firmware>
 * Diagnostics go to stderr.
 *
 * --speed X paces emulated time to X times wall time (default 1: a real 9600-bps board); 0 runs
 * as fast as the host allows. After a stall of the host it catches up by at most --catch-up-ms
 * (default 2) of wall time and forgets the rest, as a real board never runs faster to make up for
 * a slow host; a benchmark that wants emulated time to equal wall time over a run sets it large. The process ends on SIGTERM/SIGINT/SIGHUP, on EOF of stdin when stdin is a
 * pipe (unless --ignore-stdin), after --max-wall-s seconds of wall time (default 900; 0: no
 * limit), and when its parent
 * dies (PR_SET_PDEATHSIG). --eeprom FILE loads the EEPROM from FILE when it exists and saves it
 * there on exit, so settings survive a restart of the emulator like a power cycle of the board.
 *
 * One thread: the emulator, the pty and stdin are served in turn by the loop in main(), so no
 * lock is needed and nothing hangs in uart_pty_stop() (platform-notes.md).
 */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <pty.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <avr_eeprom.h>
#include <avr_ioport.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_elf.h>
#include <sim_io.h>
#include <sim_irq.h>

/* Must match firmware/cpu_map.h: PC0..PC4 carry channels 0..4. */
#define SERVO_PORT 'C'
#define SERVO_PIN_FIRST 0
#define SERVO_COUNT 5
#define EEPROM_BYTES 1024
/* How often the loop serves the pty and checks pacing, in emulated microseconds. */
#define SERVICE_PERIOD_US 100
#define NOPULSE_AFTER_US 40000
#define REPORT_CHANGE_US 1.0
#define TX_PENDING_MAX 65536
/* ATmega328p UCSR0B and its RXEN0 bit: bytes offered before the firmware enables its receiver
 * (at start-up, during a reset) would be dropped by simavr, so they wait in the pty meanwhile. */
#define UCSR0B_ADDR 0xC1
#define RXEN0_BIT 4

typedef struct {
    double speed;
    double catch_up_max_s;
    const char *link_path;
    const char *eeprom_path;
    double max_wall_s;
    int watch_stdin;
    const char *elf_path;
} options_t;

typedef struct {
    avr_cycle_count_t rise_cycle;
    avr_cycle_count_t last_rise_cycle;
    double reported_us; /* 0: nothing reported yet, or reported as nopulse */
    int high;
} pin_state_t;

typedef struct {
    avr_t *avr;
    int master_fd;
    int slave_fd;
    int uart_ready; /* the emulated UART's input fifo has room (XON) */
    avr_irq_t *uart_input;
    uint8_t rx_pending[512];
    size_t rx_len, rx_done;
    uint8_t tx_pending[TX_PENDING_MAX];
    size_t tx_len;
    pin_state_t pins[SERVO_COUNT];
} sim_t;

static volatile sig_atomic_t stop_signal;

static void on_signal(int sig)
{
    stop_signal = sig;
}

static double emulated_us(const avr_t *avr, avr_cycle_count_t cycle)
{
    return (double)cycle * 1e6 / avr->frequency;
}

#define USAGE "usage: glovearm_sim [--speed X] [--catch-up-ms M] [--link PATH] [--eeprom FILE]" \
              " [--max-wall-s S] [--ignore-stdin] FIRMWARE.elf\n"

static void usage_exit(const char *why)
{
    fprintf(stderr, "glovearm_sim: %s\n" USAGE "Try 'glovearm_sim --help'.\n", why);
    exit(2);
}

static void help_exit(void)
{
    printf(USAGE
           "Run the glovearm firmware (firmware/build/glovearm-simavr.elf) in simavr, its UART on a pty.\n"
           "stdout: 'pty PATH' first, then one line per servo pulse change (docs/protocol.md).\n"
           "\n"
           "  --speed X         emulated time per wall time; 1 a real board (default), 0 as fast as possible\n"
           "  --catch-up-ms M   after a host stall, catch up by at most M ms of wall time (default 2)\n"
           "  --link PATH       also make a symlink PATH to the pty (a fixed name across restarts)\n"
           "  --eeprom FILE     load the EEPROM from FILE if it exists, save it there on exit\n"
           "  --max-wall-s S    stop after S seconds of wall time (default 900, a guard for tests);\n"
           "                    0 runs until stopped\n"
           "  --ignore-stdin    do not stop at the end of stdin (it is watched only when it is a pipe,\n"
           "                    so that a parent's end closing stops the emulator)\n"
           "  --help            show this and exit\n"
           "\n"
           "Stops on SIGTERM, SIGINT (Ctrl-C) or SIGHUP, when its parent dies, and as above;\n"
           "last line 'exit t_us=... reason=signal|stdin|wall-limit|firmware'.\n");
    exit(0);
}

static options_t parse_options(int argc, char **argv)
{
    options_t o = { 1.0, 0.002, NULL, NULL, 900.0, 1, NULL };
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int has_value = i + 1 < argc;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            help_exit();
        } else if (strcmp(a, "--speed") == 0 && has_value) {
            o.speed = atof(argv[++i]);
        } else if (strcmp(a, "--catch-up-ms") == 0 && has_value) {
            o.catch_up_max_s = atof(argv[++i]) / 1000;
        } else if (strcmp(a, "--link") == 0 && has_value) {
            o.link_path = argv[++i];
        } else if (strcmp(a, "--eeprom") == 0 && has_value) {
            o.eeprom_path = argv[++i];
        } else if (strcmp(a, "--max-wall-s") == 0 && has_value) {
            o.max_wall_s = atof(argv[++i]);
        } else if (strcmp(a, "--ignore-stdin") == 0) {
            o.watch_stdin = 0;
        } else if (a[0] != '-' && o.elf_path == NULL) {
            o.elf_path = a;
        } else {
            static char why[160];
            snprintf(why, sizeof why, "unknown option, missing value or second firmware: '%s'", a);
            usage_exit(why);
        }
    }
    if (o.elf_path == NULL || o.speed < 0 || o.catch_up_max_s < 0 || o.max_wall_s < 0) {
        usage_exit("missing firmware or bad value");
    }
    return o;
}

/* ---- servo pins: pulse widths in emulated time ---- */

static void pin_changed(struct avr_irq_t *irq, uint32_t value, void *param)
{
    sim_t *sim = param;
    int ch = (int)(irq->irq - SERVO_PIN_FIRST);
    pin_state_t *pin = &sim->pins[ch];
    avr_cycle_count_t now = sim->avr->cycle;
    if (value && !pin->high) {
        pin->rise_cycle = now;
        pin->last_rise_cycle = now;
    } else if (!value && pin->high) {
        double width_us = emulated_us(sim->avr, now - pin->rise_cycle);
        if (pin->reported_us == 0 || fabs(width_us - pin->reported_us) >= REPORT_CHANGE_US) {
            printf("pulse t_us=%.0f ch=%d width_us=%.3f\n", emulated_us(sim->avr, now), ch, width_us);
            pin->reported_us = width_us;
        }
    }
    pin->high = value != 0;
}

static void check_silent_pins(sim_t *sim)
{
    avr_cycle_count_t limit = (avr_cycle_count_t)sim->avr->frequency / 1000000 * NOPULSE_AFTER_US;
    for (int ch = 0; ch < SERVO_COUNT; ch++) {
        pin_state_t *pin = &sim->pins[ch];
        if (pin->reported_us != 0 && sim->avr->cycle - pin->last_rise_cycle > limit) {
            printf("nopulse t_us=%.0f ch=%d\n", emulated_us(sim->avr, sim->avr->cycle), ch);
            pin->reported_us = 0;
        }
    }
}

static void connect_pins(sim_t *sim)
{
    for (int ch = 0; ch < SERVO_COUNT; ch++) {
        avr_irq_t *irq = avr_io_getirq(sim->avr, AVR_IOCTL_IOPORT_GETIRQ(SERVO_PORT), SERVO_PIN_FIRST + ch);
        avr_irq_register_notify(irq, pin_changed, sim);
    }
}

/* ---- UART0 <-> pty ---- */

static void uart_output(struct avr_irq_t *irq, uint32_t value, void *param)
{
    (void)irq;
    sim_t *sim = param;
    if (sim->tx_len < TX_PENDING_MAX) {
        sim->tx_pending[sim->tx_len++] = (uint8_t)value;
    }
}

static void uart_xon(struct avr_irq_t *irq, uint32_t value, void *param)
{
    (void)irq;
    (void)value;
    ((sim_t *)param)->uart_ready = 1;
}

static void uart_xoff(struct avr_irq_t *irq, uint32_t value, void *param)
{
    (void)irq;
    (void)value;
    ((sim_t *)param)->uart_ready = 0;
}

static void open_pty(sim_t *sim, const options_t *o)
{
    struct termios raw;
    memset(&raw, 0, sizeof(raw));
    cfmakeraw(&raw); /* no echo, no CR/LF translation: the firmware's bytes pass unchanged */
    char slave_name[256];
    if (openpty(&sim->master_fd, &sim->slave_fd, slave_name, &raw, NULL) != 0) {
        perror("glovearm_sim: openpty");
        exit(1);
    }
    /* The slave stays open here too, so the pty survives clients that come and go. */
    fcntl(sim->master_fd, F_SETFL, fcntl(sim->master_fd, F_GETFL) | O_NONBLOCK);
    printf("pty %s\n", slave_name);
    if (o->link_path != NULL) {
        unlink(o->link_path);
        if (symlink(slave_name, o->link_path) != 0) {
            perror("glovearm_sim: symlink");
            exit(1);
        }
        printf("link %s\n", o->link_path);
    }
}

static void connect_uart(sim_t *sim)
{
    uint32_t flags = 0;
    avr_ioctl(sim->avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
    /* No console echo; no sleeping while the firmware polls the UART (slower than real time). */
    flags &= ~(uint32_t)(AVR_UART_FLAG_STDIO | AVR_UART_FLAG_POLL_SLEEP);
    avr_ioctl(sim->avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
    avr_irq_register_notify(avr_io_getirq(sim->avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT),
                            uart_output, sim);
    avr_irq_register_notify(avr_io_getirq(sim->avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON),
                            uart_xon, sim);
    avr_irq_register_notify(avr_io_getirq(sim->avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF),
                            uart_xoff, sim);
    sim->uart_input = avr_io_getirq(sim->avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
    sim->uart_ready = 1;
}

static void serve_pty(sim_t *sim)
{
    if (sim->tx_len > 0) {
        ssize_t n = write(sim->master_fd, sim->tx_pending, sim->tx_len);
        if (n > 0) {
            memmove(sim->tx_pending, sim->tx_pending + n, sim->tx_len - (size_t)n);
            sim->tx_len -= (size_t)n;
        }
    }
    if (sim->rx_done == sim->rx_len) {
        ssize_t n = read(sim->master_fd, sim->rx_pending, sizeof(sim->rx_pending));
        sim->rx_len = n > 0 ? (size_t)n : 0;
        sim->rx_done = 0;
    }
    /* The UART's own fifo paces the bytes at the line rate; XOFF says it is full. */
    int receiving = (sim->avr->data[UCSR0B_ADDR] >> RXEN0_BIT) & 1;
    while (receiving && sim->uart_ready && sim->rx_done < sim->rx_len) {
        avr_raise_irq(sim->uart_input, sim->rx_pending[sim->rx_done++]);
    }
}

/* ---- EEPROM file ---- */

static void eeprom_transfer(sim_t *sim, const char *path, int load)
{
    uint8_t bytes[EEPROM_BYTES];
    avr_eeprom_desc_t desc = { bytes, 0, EEPROM_BYTES };
    if (load) {
        FILE *f = fopen(path, "rb");
        if (f == NULL) {
            return; /* first run: the erased EEPROM of a new chip */
        }
        size_t n = fread(bytes, 1, EEPROM_BYTES, f);
        fclose(f);
        desc.size = (uint32_t)n;
        avr_ioctl(sim->avr, AVR_IOCTL_EEPROM_SET, &desc);
        return;
    }
    avr_ioctl(sim->avr, AVR_IOCTL_EEPROM_GET, &desc);
    FILE *f = fopen(path, "wb");
    if (f == NULL || fwrite(desc.ee, 1, desc.size, f) != desc.size) {
        perror("glovearm_sim: saving EEPROM");
    }
    if (f != NULL) {
        fclose(f);
    }
}

/* ---- time ---- */

static double wall_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec / 1e9;
}

/* Sleeping firmware asks simavr to wait; pacing is done in pace() instead, for every speed. */
static void no_sleep(avr_t *avr, avr_cycle_count_t how_long)
{
    (void)avr;
    (void)how_long;
}

/* Keeps emulated time at `speed` times wall time; after a stall catches up by at most
 * catch_up_max_s, so a 9600-bps line stays 9600 bps seen from the host. */
static void pace(const sim_t *sim, double speed, double catch_up_max_s, double *wall_start)
{
    if (speed == 0) {
        return;
    }
    double ahead_s = emulated_us(sim->avr, sim->avr->cycle) / 1e6 / speed - (wall_s() - *wall_start);
    if (ahead_s > 0.0005) {
        struct timespec ts = { (time_t)ahead_s, (long)((ahead_s - (time_t)ahead_s) * 1e9) };
        nanosleep(&ts, NULL);
    } else if (ahead_s < -catch_up_max_s) {
        *wall_start += -ahead_s - catch_up_max_s;
    }
}

static int stdin_closed(void)
{
    char buf[256];
    ssize_t n = read(STDIN_FILENO, buf, sizeof(buf));
    return n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR);
}

/* ---- start-up ---- */

static void die_with_parent(void)
{
    pid_t parent = getppid();
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) {
        exit(1); /* the parent died before prctl took effect */
    }
}

static void install_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof(sa));
    sa.sa_handler = on_signal;
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
    signal(SIGPIPE, SIG_IGN);
}

static avr_t *load_firmware(const char *path)
{
    elf_firmware_t fw;
    memset(&fw, 0, sizeof(fw));
    /* libsimavr prints its loading chatter on stdout: keep stdout for the events. */
    fflush(stdout);
    int saved_stdout = dup(STDOUT_FILENO);
    dup2(STDERR_FILENO, STDOUT_FILENO);
    int read_status = elf_read_firmware(path, &fw);
    fflush(stdout);
    dup2(saved_stdout, STDOUT_FILENO);
    close(saved_stdout);
    if (read_status != 0) {
        fprintf(stderr, "glovearm_sim: cannot read %s (run make firmware)\n", path);
        exit(1);
    }
    if (fw.mmcu[0] == '\0') {
        fprintf(stderr, "glovearm_sim: %s has no .mmcu section: use the SIMAVR build\n", path);
        exit(1);
    }
    avr_t *avr = avr_make_mcu_by_name(fw.mmcu);
    if (avr == NULL) {
        fprintf(stderr, "glovearm_sim: unknown MCU %s\n", fw.mmcu);
        exit(1);
    }
    avr_init(avr);
    avr_load_firmware(avr, &fw);
    avr->sleep = no_sleep;
    avr->log = 0;
    return avr;
}

static const char *run(sim_t *sim, const options_t *o)
{
    double wall_start = wall_s();
    double pace_start = wall_start;
    avr_cycle_count_t service_cycles = (avr_cycle_count_t)sim->avr->frequency / 1000000 * SERVICE_PERIOD_US;
    avr_cycle_count_t next_service = 0;
    for (;;) {
        int state = avr_run(sim->avr);
        if (state == cpu_Done || state == cpu_Crashed) {
            return "firmware";
        }
        if (sim->avr->cycle < next_service) {
            continue;
        }
        next_service = sim->avr->cycle + service_cycles;
        serve_pty(sim);
        check_silent_pins(sim);
        if (stop_signal) {
            return "signal";
        }
        if (o->watch_stdin && stdin_closed()) {
            return "stdin";
        }
        if (o->max_wall_s > 0 && wall_s() - wall_start > o->max_wall_s) {
            return "wall-limit";
        }
        pace(sim, o->speed, o->catch_up_max_s, &pace_start);
    }
}

int main(int argc, char **argv)
{
    setvbuf(stdout, NULL, _IOLBF, 0);
    options_t o = parse_options(argc, argv);
    die_with_parent();
    install_signals();
    /* Only a pipe's end is a parent saying "stop": a shell's `glovearm_sim ... &` gives it
     * /dev/null (EOF at once) or leaves the terminal (reading it in the background would stop the
     * process), and stdin may be closed. */
    struct stat in;
    if (o.watch_stdin && (fstat(STDIN_FILENO, &in) != 0 || !(S_ISFIFO(in.st_mode) || S_ISSOCK(in.st_mode)))) {
        o.watch_stdin = 0;
    }
    if (o.watch_stdin) {
        fcntl(STDIN_FILENO, F_SETFL, fcntl(STDIN_FILENO, F_GETFL) | O_NONBLOCK);
    }
    static sim_t sim;
    sim.avr = load_firmware(o.elf_path);
    if (o.eeprom_path != NULL) {
        eeprom_transfer(&sim, o.eeprom_path, 1);
    }
    open_pty(&sim, &o);
    connect_uart(&sim);
    connect_pins(&sim);
    const char *reason = run(&sim, &o);
    serve_pty(&sim);
    if (o.eeprom_path != NULL) {
        eeprom_transfer(&sim, o.eeprom_path, 0);
    }
    if (o.link_path != NULL) {
        unlink(o.link_path);
    }
    printf("exit t_us=%.0f reason=%s\n", emulated_us(sim.avr, sim.avr->cycle), reason);
    avr_terminate(sim.avr);
    return strcmp(reason, "firmware") == 0 ? 1 : 0;
}
