/* mouse.c - see mouse.h. */
#include <string.h>

#include "mouse.h"

#define WM_FIRST 0x0200
enum { MOVE, LDOWN, LUP, LDBL, RDOWN, RUP, RDBL, MDOWN, MUP, MDBL };

void bgi_mouse_init(bgi_mouse *m)
{
    memset(m, 0, sizeof *m);
    pthread_mutex_init(&m->lock, NULL);
    m->w = 640;
    m->h = 480;
    m->fx = 320;
    m->fy = 240;
    m->lim[0][1] = 639;
    m->lim[1][1] = 479;
}

void bgi_mouse_fini(bgi_mouse *m) { pthread_mutex_destroy(&m->lock); }

static int clampi(double v, int hi)
{
    return v < 0 ? 0 : v > hi ? hi : (int)v;
}

void bgi_mouse_set_screen(bgi_mouse *m, int w, int h)
{
    if (w <= 0 || h <= 0)
        return;
    pthread_mutex_lock(&m->lock);
    m->w = w;
    m->h = h;
    m->lim[0][0] = m->lim[1][0] = 0;
    m->lim[0][1] = w - 1;
    m->lim[1][1] = h - 1;
    m->fx = m->fx > w - 1 ? w - 1 : m->fx;
    m->fy = m->fy > h - 1 ? h - 1 : m->fy;
    m->serial++;
    pthread_mutex_unlock(&m->lock);
}

/* Queues an event of kind k at the current position (lock held). */
static void record(bgi_mouse *m, int k)
{
    int x = clampi(m->fx, m->w - 1), y = clampi(m->fy, m->h - 1);
    bgi_mouse_kindq *q = &m->kinds[k];
    if (k == MOVE && q->n > 0) { /* motion: only the latest position matters */
        q->q[(q->head + q->n - 1) % BGI_MOUSE_QUEUE] = (bgi_mouse_click){x, y};
    } else {
        if (q->n == BGI_MOUSE_QUEUE) { /* full: the oldest goes */
            q->head = (q->head + 1) % BGI_MOUSE_QUEUE;
            q->n--;
        }
        q->q[(q->head + q->n) % BGI_MOUSE_QUEUE] = (bgi_mouse_click){x, y};
        q->n++;
    }
    if (m->handler[k] && m->due_n < (int)(sizeof m->due / sizeof m->due[0])) {
        int i = (m->due_head + m->due_n++) % (int)(sizeof m->due / sizeof m->due[0]);
        m->due[i].kind = k;
        m->due[i].x = x;
        m->due[i].y = y;
    }
}

void bgi_mouse_motion_rel(bgi_mouse *m, int dx, int dy)
{
    pthread_mutex_lock(&m->lock);
    double nx = m->fx + dx, ny = m->fy + dy;
    m->fx = nx < m->lim[0][0] ? m->lim[0][0] : nx > m->lim[0][1] ? m->lim[0][1] : nx;
    m->fy = ny < m->lim[1][0] ? m->lim[1][0] : ny > m->lim[1][1] ? m->lim[1][1] : ny;
    m->serial++;
    record(m, MOVE);
    pthread_mutex_unlock(&m->lock);
}

void bgi_mouse_motion_abs(bgi_mouse *m, int axis, int value, int min, int max)
{
    pthread_mutex_lock(&m->lock);
    int span = axis ? m->h - 1 : m->w - 1;
    double v = max > min ? (double)(value - min) * span / (max - min) : 0;
    v = v < 0 ? 0 : v > span ? span : v;
    int a = axis ? 1 : 0;
    v = v < m->lim[a][0] ? m->lim[a][0] : v > m->lim[a][1] ? m->lim[a][1] : v;
    if (axis)
        m->fy = v;
    else
        m->fx = v;
    m->serial++;
    record(m, MOVE);
    pthread_mutex_unlock(&m->lock);
}

void bgi_mouse_button(bgi_mouse *m, int button, bool down, uint64_t ms)
{
    static const int base[3] = {LDOWN, RDOWN, MDOWN};
    if (button < 0 || button > 2)
        return;
    pthread_mutex_lock(&m->lock);
    if (down)
        m->buttons |= 1u << button;
    else
        m->buttons &= ~(1u << button);
    if (down) {
        record(m, base[button]);
        /* a second press soon after the first: also a double click */
        if (m->last_down_ms[button] && ms - m->last_down_ms[button] <= BGI_MOUSE_DBLCLK_MS) {
            record(m, base[button] + 2);
            m->last_down_ms[button] = 0;
        } else {
            m->last_down_ms[button] = ms ? ms : 1;
        }
    } else {
        record(m, base[button] + 1);
    }
    pthread_mutex_unlock(&m->lock);
}

void bgi_mouse_warp(bgi_mouse *m, int x, int y)
{
    pthread_mutex_lock(&m->lock);
    m->fx = x < m->lim[0][0] ? m->lim[0][0] : x > m->lim[0][1] ? m->lim[0][1] : x;
    m->fy = y < m->lim[1][0] ? m->lim[1][0] : y > m->lim[1][1] ? m->lim[1][1] : y;
    m->serial++;
    record(m, MOVE);
    pthread_mutex_unlock(&m->lock);
}

void bgi_mouse_set_limits(bgi_mouse *m, int axis, int lo, int hi)
{
    int a = axis ? 1 : 0;
    if (lo > hi) {
        int t = lo;
        lo = hi;
        hi = t;
    }
    pthread_mutex_lock(&m->lock);
    int top = (a ? m->h : m->w) - 1;
    lo = lo < 0 ? 0 : lo > top ? top : lo;
    hi = hi < 0 ? 0 : hi > top ? top : hi;
    m->lim[a][0] = lo;
    m->lim[a][1] = hi;
    double *f = a ? &m->fy : &m->fx;
    *f = *f < lo ? lo : *f > hi ? hi : *f;
    m->serial++;
    pthread_mutex_unlock(&m->lock);
}

void bgi_mouse_reset(bgi_mouse *m)
{
    pthread_mutex_lock(&m->lock);
    m->lim[0][0] = m->lim[1][0] = 0;
    m->lim[0][1] = m->w - 1;
    m->lim[1][1] = m->h - 1;
    m->fx = m->w / 2;
    m->fy = m->h / 2;
    m->hidden = true;
    m->serial++;
    pthread_mutex_unlock(&m->lock);
}

void bgi_mouse_dispatch(bgi_mouse *m)
{
    for (;;) {
        pthread_mutex_lock(&m->lock);
        if (m->due_n == 0) {
            pthread_mutex_unlock(&m->lock);
            return;
        }
        int i = m->due_head;
        m->due_head = (m->due_head + 1) % (int)(sizeof m->due / sizeof m->due[0]);
        m->due_n--;
        void (*h)(int, int) = m->handler[m->due[i].kind];
        int x = m->due[i].x, y = m->due[i].y;
        pthread_mutex_unlock(&m->lock); /* the handler may call us back */
        if (h)
            h(x, y);
    }
}

static int kind_index(int kind)
{
    int k = kind - WM_FIRST;
    return k >= 0 && k < BGI_MOUSE_KINDS ? k : -1;
}

int bgi_mouse_getx(bgi_mouse *m)
{
    pthread_mutex_lock(&m->lock);
    int x = clampi(m->fx, m->w - 1);
    pthread_mutex_unlock(&m->lock);
    return x;
}

int bgi_mouse_gety(bgi_mouse *m)
{
    pthread_mutex_lock(&m->lock);
    int y = clampi(m->fy, m->h - 1);
    pthread_mutex_unlock(&m->lock);
    return y;
}

bool bgi_mouse_isclick(bgi_mouse *m, int kind)
{
    int k = kind_index(kind);
    if (k < 0)
        return false;
    pthread_mutex_lock(&m->lock);
    bool r = m->kinds[k].n > 0;
    pthread_mutex_unlock(&m->lock);
    return r;
}

void bgi_mouse_getclick(bgi_mouse *m, int kind, int *x, int *y)
{
    int k = kind_index(kind), rx = -1, ry = -1;
    if (k >= 0) {
        pthread_mutex_lock(&m->lock);
        bgi_mouse_kindq *q = &m->kinds[k];
        if (q->n > 0) {
            rx = q->q[q->head].x;
            ry = q->q[q->head].y;
            q->head = (q->head + 1) % BGI_MOUSE_QUEUE;
            q->n--;
        }
        pthread_mutex_unlock(&m->lock);
    }
    if (x)
        *x = rx;
    if (y)
        *y = ry;
}

void bgi_mouse_clearclick(bgi_mouse *m, int kind)
{
    int k = kind_index(kind);
    if (k < 0)
        return;
    pthread_mutex_lock(&m->lock);
    m->kinds[k].n = 0;
    m->kinds[k].head = 0;
    pthread_mutex_unlock(&m->lock);
}

void bgi_mouse_sethandler(bgi_mouse *m, int kind, void (*handler)(int x, int y))
{
    int k = kind_index(kind);
    if (k < 0)
        return;
    pthread_mutex_lock(&m->lock);
    m->handler[k] = handler;
    pthread_mutex_unlock(&m->lock);
}
