// The recordings panel: the server's session recordings, each with its download link and the
// command that opens it in the Rerun viewer (the downloaded file, and the file on the server).

import { button, element } from "./dom";
import type { RecordingList } from "./protocol";
import type { Rest } from "./rest";

export class RecordingsPanel {
  private readonly list = element("ul", { id: "recordings" });
  private readonly hint = element("p", { id: "recording-hint", class: "hint" });
  readonly panel: HTMLElement;
  /// Lists asked for again while the running session's recording had no header yet.
  private retries = 0;

  /// `current` names the running session's recording, if it has one.
  constructor(
    private readonly rest: Rest,
    private readonly current: () => string | null,
  ) {
    this.panel = element(
      "section",
      { id: "recordings-panel" },
      element("h2", {}, "Recordings ", button("refresh", "refresh-recordings", () => void this.refresh())),
      this.hint,
      this.list,
    );
  }

  /// Lists the server's recordings afresh.
  async refresh() {
    let list: RecordingList;
    try {
      list = await this.rest.recordings();
    } catch (e) {
      this.hint.textContent = `cannot list recordings: ${(e as Error).message}`;
      return;
    }
    if (!list.enabled) {
      this.hint.textContent = list.message ?? "sessions are not recorded";
      this.list.replaceChildren();
      return;
    }
    this.hint.textContent = `Every session is recorded on the server in ${list.dir}/. Download one and open it in ${list.viewer}:`;
    const current = this.current();
    this.list.replaceChildren(
      ...list.recordings.slice(0, 10).map((r) =>
        element(
          "li",
          { "data-name": r.name },
          element("a", { href: r.url, download: r.name }, r.name),
          ` ${(r.bytes / 1024).toFixed(0)} KiB${r.name === current ? " (this session, still recording)" : ""}`,
          element("code", { class: "downloaded" }, `rerun ${r.name}`),
          element("code", { class: "on-server", title: "on the server's machine" }, r.open_command),
        ),
      ),
    );
    // The running session's file is listed once it has its header, when an arm first steps:
    // looked for again a little later until then.
    if (current && !list.recordings.some((r) => r.name === current) && this.retries < 20) {
      this.retries += 1;
      window.setTimeout(() => void this.refresh(), 500);
    } else {
      this.retries = 0;
    }
  }
}
