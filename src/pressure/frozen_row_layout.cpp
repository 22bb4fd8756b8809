#include "frozen_row_layout.hpp"

#include <algorithm>
#include <numeric>

namespace wisp {

namespace {
std::vector<int> offsets_of(const std::vector<int>& counts) {
    std::vector<int> at(counts.size(), 0);
    std::exclusive_scan(counts.begin(), counts.end(), at.begin(), 0);
    return at;
}

std::vector<int> times(std::vector<int> v, int k) {
    for (int& x : v) x *= k;
    return v;
}
}  // namespace

void FrozenRowLayout::freeze(const LinearSystem& system, MPI_Comm comm) {
    global_rows_ = system.global_rows;
    const int largest_id = system.global_row_id.empty()
                               ? -1 : *std::max_element(system.global_row_id.begin(), system.global_row_id.end());
    row_of_id_.assign(largest_id + 1, -1);
    for (int g = 0; g < global_rows_; ++g) row_of_id_[system.global_row_id[g]] = g;
    int ranks = 1;
    MPI_Comm_size(comm, &ranks);
    first_row_.resize(ranks + 1);
    MPI_Allgather(&system.first_row, 1, MPI_INT, first_row_.data(), 1, MPI_INT, comm);
    first_row_[ranks] = global_rows_;
}

bool FrozenRowLayout::fits(const LinearSystem& system) const {
    if (system.global_rows != global_rows_ || static_cast<int>(system.global_row_id.size()) != global_rows_) return false;
    const int ids = static_cast<int>(row_of_id_.size());
    return std::all_of(system.global_row_id.begin(), system.global_row_id.end(),
                       [&](int id) { return id < ids && row_of_id_[id] >= 0; });
}

int FrozenRowLayout::owner(int frozen_row) const {
    return static_cast<int>(std::upper_bound(first_row_.begin(), first_row_.end() - 1, frozen_row) - first_row_.begin()) - 1;
}

void FrozenRowLayout::gather(const LinearSystem& system, LinearSystem& frozen, MPI_Comm comm) {
    const int n = system.rows(), first = system.first_row, ranks = static_cast<int>(first_row_.size()) - 1;
    int me = 0;
    MPI_Comm_rank(comm, &me);
    to_frozen_.resize(global_rows_);
#pragma omp parallel for schedule(static)
    for (int g = 0; g < global_rows_; ++g) to_frozen_[g] = row_of_id_[system.global_row_id[g]];

    // Where each local row goes, and how much goes to each other rank; the rows that stay
    // (most: those whose particles are still in this rank's share) are copied, not sent.
    const int my_first = first_row_[me], rows = first_row_[me + 1] - my_first;
    std::vector<int> destination(n), send_entries(ranks, 0), recv_entries(ranks);
    send_rows_.assign(ranks, 0), recv_rows_.resize(ranks);
    staying_.clear();
    for (int i = 0; i < n; ++i) {
        const int f = to_frozen_[first + i], d = owner(f);
        destination[i] = d;
        if (d == me) staying_.emplace_back(i, f - my_first);
        else ++send_rows_[d], send_entries[d] += system.row_start[i + 1] - system.row_start[i];
    }
    MPI_Alltoall(send_rows_.data(), 1, MPI_INT, recv_rows_.data(), 1, MPI_INT, comm);
    MPI_Alltoall(send_entries.data(), 1, MPI_INT, recv_entries.data(), 1, MPI_INT, comm);
    send_at_ = offsets_of(send_rows_), recv_at_ = offsets_of(recv_rows_);
    const std::vector<int> send_entries_at = offsets_of(send_entries), recv_entries_at = offsets_of(recv_entries);
    const int sent = n - static_cast<int>(staying_.size());

    // The rows sent, in the order sent (by destination, then as assembled), renumbered: per
    // row (frozen row, length) and (rhs, guess); then the entries.
    sent_order_.resize(sent);
    std::vector<int> next_row = send_at_, next_entry = send_entries_at;
    std::vector<int> head(2 * sent), col(send_entries_at.back() + send_entries.back());
    std::vector<double> row_values(2 * sent), value(col.size());
    for (int i = 0; i < n; ++i) {
        const int d = destination[i];
        if (d == me) continue;
        const int k = next_row[d]++;
        const int begin = system.row_start[i], length = system.row_start[i + 1] - begin;
        sent_order_[k] = i;
        head[2 * k] = to_frozen_[first + i], head[2 * k + 1] = length;
        row_values[2 * k] = system.rhs[i], row_values[2 * k + 1] = system.solution[i];
        int& e = next_entry[d];
        for (int q = begin; q < begin + length; ++q, ++e) col[e] = to_frozen_[system.col[q]], value[e] = system.value[q];
    }
    const int received = std::accumulate(recv_rows_.begin(), recv_rows_.end(), 0);
    const int received_entries = std::accumulate(recv_entries.begin(), recv_entries.end(), 0);
    std::vector<int> head_in(2 * received), col_in(received_entries);
    std::vector<double> row_values_in(2 * received), value_in(received_entries);
    const std::vector<int> two_send = times(send_rows_, 2), two_send_at = times(send_at_, 2);
    const std::vector<int> two_recv = times(recv_rows_, 2), two_recv_at = times(recv_at_, 2);
    MPI_Alltoallv(head.data(), two_send.data(), two_send_at.data(), MPI_INT, head_in.data(), two_recv.data(),
                  two_recv_at.data(), MPI_INT, comm);
    MPI_Alltoallv(row_values.data(), two_send.data(), two_send_at.data(), MPI_DOUBLE, row_values_in.data(),
                  two_recv.data(), two_recv_at.data(), MPI_DOUBLE, comm);
    MPI_Alltoallv(col.data(), send_entries.data(), send_entries_at.data(), MPI_INT, col_in.data(), recv_entries.data(),
                  recv_entries_at.data(), MPI_INT, comm);
    MPI_Alltoallv(value.data(), send_entries.data(), send_entries_at.data(), MPI_DOUBLE, value_in.data(),
                  recv_entries.data(), recv_entries_at.data(), MPI_DOUBLE, comm);

    // This rank's frozen rows, in their order: the rows that stayed, then those received.
    frozen.first_row = my_first, frozen.global_rows = global_rows_, frozen.team = system.team;
    frozen.row_start.assign(rows + 1, 0);
    frozen.rhs.resize(rows), frozen.solution.resize(rows);
    for (const auto& [i, r] : staying_) frozen.row_start[r + 1] = system.row_start[i + 1] - system.row_start[i];
    received_row_.resize(received);
    for (int k = 0; k < received; ++k) {
        const int r = head_in[2 * k] - my_first;
        received_row_[k] = r;
        frozen.row_start[r + 1] = head_in[2 * k + 1];
        frozen.rhs[r] = row_values_in[2 * k], frozen.solution[r] = row_values_in[2 * k + 1];
    }
    std::partial_sum(frozen.row_start.begin(), frozen.row_start.end(), frozen.row_start.begin());
    frozen.col.resize(frozen.row_start[rows]), frozen.value.resize(frozen.row_start[rows]);
    const int staying = static_cast<int>(staying_.size());
#pragma omp parallel for schedule(static)
    for (int k = 0; k < staying; ++k) {
        const auto [i, r] = staying_[k];
        frozen.rhs[r] = system.rhs[i], frozen.solution[r] = system.solution[i];
        for (int q = system.row_start[i], e = frozen.row_start[r]; q < system.row_start[i + 1]; ++q, ++e)
            frozen.col[e] = to_frozen_[system.col[q]], frozen.value[e] = system.value[q];
    }
    for (int k = 0, e = 0; k < received; ++k) {
        const int r = received_row_[k], length = head_in[2 * k + 1];
        std::copy_n(col_in.begin() + e, length, frozen.col.begin() + frozen.row_start[r]);
        std::copy_n(value_in.begin() + e, length, frozen.value.begin() + frozen.row_start[r]);
        e += length;
    }
}

void FrozenRowLayout::return_solution(const LinearSystem& frozen, LinearSystem& system, MPI_Comm comm) {
    for (const auto& [i, r] : staying_) system.solution[i] = frozen.solution[r];
    std::vector<double> out(received_row_.size()), back(sent_order_.size());
    for (std::size_t k = 0; k < received_row_.size(); ++k) out[k] = frozen.solution[received_row_[k]];
    MPI_Alltoallv(out.data(), recv_rows_.data(), recv_at_.data(), MPI_DOUBLE, back.data(), send_rows_.data(),
                  send_at_.data(), MPI_DOUBLE, comm);
    for (std::size_t k = 0; k < sent_order_.size(); ++k) system.solution[sent_order_[k]] = back[k];
}

}  // namespace wisp
