// Browser entry point: boots the app; everything lives in src/app.
import { boot } from './app/boot';

void boot();
