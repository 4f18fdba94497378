// "About this object": the manifest's description, credits, licence and accession number for
// visitors, in a disclosure so it does not crowd the controls. Plain text only (textContent).
import type { ObjectManifest } from '../dataset';
import { STRINGS } from './strings';

export interface AboutPanel {
  /** modelNotes: "about the model" paragraphs (reciprocity, kinetics, band, made), shown after the object's. */
  show(manifest: ObjectManifest, modelNotes?: readonly string[]): void;
}

export function createAboutPanel(host: HTMLElement): AboutPanel {
  const details = document.createElement('details');
  details.className = 'group about';
  const summary = document.createElement('summary');
  summary.textContent = STRINGS.aboutObject;
  const body = document.createElement('div');
  details.append(summary, body);
  host.prepend(details);
  return {
    show(m, modelNotes = []) {
      const rows: [string, string | undefined][] = [
        ['', m.description],
        [STRINGS.credits, m.credits],
        [STRINGS.licence, m.licence],
        [STRINGS.accession, m.accession],
      ];
      body.replaceChildren(
        ...rows
          .filter(([, v]) => v)
          .map(([label, value]) => {
            const p = document.createElement('p');
            if (label) {
              const b = document.createElement('strong');
              b.textContent = `${label}: `;
              p.append(b);
            }
            p.append(document.createTextNode(value!));
            return p;
          }),
      );
      if (modelNotes.length > 0) {
        const h = document.createElement('h3');
        h.textContent = STRINGS.aboutModel;
        body.append(h, ...modelNotes.map((t) => {
          const p = document.createElement('p');
          p.className = 'model-note';
          p.textContent = t;
          return p;
        }));
      }
    },
  };
}
