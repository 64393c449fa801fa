#include <focal/core/progress.h>

#include <algorithm>
#include <cmath>

namespace focal {

ProgressCounter::ProgressCounter(const ProgressCallback& callback, std::int64_t total, double step)
    : m_callback(callback), m_total(std::max<std::int64_t>(total, 1)),
      m_step_units(
          std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(step * static_cast<double>(m_total))))),
      m_next_report(std::min(m_step_units, m_total)) {}

void ProgressCounter::advance(std::int64_t units) {
  if (!m_callback) return;
  const std::int64_t done = std::min(m_done.fetch_add(units, std::memory_order_relaxed) + units, m_total);
  if (done < m_next_report.load(std::memory_order_relaxed)) return;
  const std::lock_guard lock(m_mutex);
  // another thread may have reported a later count meanwhile: the fraction never goes back
  const std::int64_t now = std::min(m_done.load(std::memory_order_relaxed), m_total);
  if (now <= m_reported) return;
  m_reported = now;
  m_next_report.store(now >= m_total ? INT64_MAX : std::min(now + m_step_units, m_total), std::memory_order_relaxed);
  m_callback(static_cast<double>(now) / static_cast<double>(m_total));
}

} // namespace focal
